/**
 * @file    vtkPreIntegrationComponentTables.h
 * @brief   The tables of several channels (private helper): one vtkPreIntegrationTable
 *          and its textures per visible mixed component, or a dependent input's opacity
 *          and (LA) colour tables.
 *
 * Each visible component's table is built from its proxy property
 * (vtkPreIntegrationComponents::GetComponentProperty: a lone component's functions,
 * unit distance u w and colour w^2 c) over its channel's range in the volume texture
 * (vtkPreIntegrationVolumeTexture::UploadComponents), with the mapper's table's
 * settings (method, size). The textures are cached per component as for one scalar
 * (vtkPreIntegrationTableTextures): a change of one component remakes its table only.
 * Knows no transfer-function math and nothing of the slices that read the textures.
 */
#ifndef vtkPreIntegrationComponentTables_h
#define vtkPreIntegrationComponentTables_h

#include "vtkNew.h"
#include "vtkPreIntegrationTableTextures.h"
#include "vtkType.h"

#include <string>

class vtkImageData;
class vtkPreIntegrationComponents;
class vtkPreIntegrationVolumeTexture;
struct vtkPreIntegrationInputInfo;
class vtkOpenGLRenderWindow;
class vtkPreIntegrationTable;
class vtkVolumeProperty;
class vtkWindow;

class vtkPreIntegrationComponentTables
{
public:
  static constexpr int MaximumComponents = 4;
  vtkPreIntegrationComponentTables();
  ~vtkPreIntegrationComponentTables();

  /**
   * The n entries (properties[k] over ranges[k], modes[k]: 0 pre-integrated, 1
   * post-classification; fronts[k]: with the front-weighted fractions) for slab length
   * distance, with settings' method and table size; uploads counts the tables made. False
   * with error on failure. GetEntry(k) returns them until the next call.
   */
  bool Update(vtkOpenGLRenderWindow* window, vtkPreIntegrationTable* settings, int n,
    vtkVolumeProperty* const* properties, const double (*ranges)[2], const int* modes,
    const bool* fronts, double distance, int& uploads, std::string& error);
  const vtkPreIntegrationTableTextures::Entry* GetEntry(int k) const { return this->Last[k]; }
  /**
   * Update with the tables of info's channels: mixed, one per visible component (its
   * proxy property over its channel's range, mode); dependent, the opacity table over the
   * last component's range (pre-integrated with its front-weighted fractions, which weigh
   * the colours at the slab's ends) and, for LA, the colour table over component 0's
   * range (post-classification: its transfer function). Returns the first entry (the one
   * the passes take as theirs), nullptr with error.
   */
  const vtkPreIntegrationTableTextures::Entry* UpdateFor(vtkOpenGLRenderWindow* window,
    vtkPreIntegrationTable* settings, const vtkPreIntegrationInputInfo& info,
    vtkPreIntegrationComponents& components, const vtkPreIntegrationVolumeTexture& volume,
    int mode, double distance, int& uploads, std::string& error);

  void ReleaseGraphicsResources(vtkWindow* window);
  /** Forgets the textures without a GL call (their window is gone). */
  void Drop();
  /** Bytes of the cached table textures. */
  vtkIdType GetMemorySize() const;

private:
  vtkPreIntegrationComponentTables(const vtkPreIntegrationComponentTables&) = delete;
  void operator=(const vtkPreIntegrationComponentTables&) = delete;

  vtkNew<vtkPreIntegrationTable> Tables[MaximumComponents];
  vtkNew<vtkImageData> Inputs[MaximumComponents]; // two points: the channel's range
  vtkPreIntegrationTableTextures Textures[MaximumComponents];
  const vtkPreIntegrationTableTextures::Entry* Last[MaximumComponents] = {};
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationComponentTables.h
