/**
 * @file    vtkPreIntegrationMask.h
 * @brief   vtkPreIntegratedVolumeMapper's mask (private helper): a binary mask input as a
 *          3D texture, 255 where the mask's value is above 0, 0 elsewhere.
 *
 * VTK 9.1's GPU ray caster reads its mask with nearest interpolation at each sample's
 * texture coordinate and skips the samples where it is 0 or below
 * (vtkVolumeShaderComposer.h, BinaryMaskImplementation): along a ray the mask is
 * piecewise constant. The slab shaders read this texture with nearest filtering (MASK).
 * The mask must have the volume's texture size (its point or cell count per axis, as the
 * volume is uploaded): VTK stretches another size over the box without a word, which is
 * never what a user means. A label map (LabelMapMaskType) is uploaded as each voxel's
 * layer of the label tables (vtkPreIntegrationLabelMap: the layer of its value, 0 for a
 * value without functions of its own), so the shader reads the layer directly. Knows
 * nothing of the vtkVolumeProperty nor of how the texture is sampled.
 */
#ifndef vtkPreIntegrationMask_h
#define vtkPreIntegrationMask_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <map>
#include <string>

class vtkDataArray;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class vtkPreIntegrationMask
{
public:
  vtkPreIntegrationMask();
  ~vtkPreIntegrationMask();

  /**
   * Uploads mask's scalars (point or cell data as cells says, one component, size[3]
   * values) unless they are what is uploaded; false with error when they do not fit.
   * layers: nullptr for a binary mask (255 where above 0), else the label map's layer
   * of each label value (the value rounded; others 0).
   */
  bool Update(vtkOpenGLRenderWindow* window, vtkImageData* mask, bool cells, const int size[3],
    const std::map<int, int>* layers, std::string& error);

  vtkTextureObject* GetTexture() const { return this->Texture; }
  /** Bytes of the texture (0 when none). */
  vtkIdType GetMemorySize() const { return this->MemorySize; }

  void ReleaseGraphicsResources(vtkWindow* window);
  /** Forgets the texture without a GL call (its window is gone). */
  void Drop();

private:
  vtkPreIntegrationMask(const vtkPreIntegrationMask&) = delete;
  void operator=(const vtkPreIntegrationMask&) = delete;

  vtkSmartPointer<vtkTextureObject> Texture;
  vtkDataArray* Uploaded = nullptr;
  vtkMTimeType UploadedMTime = 0;
  bool UploadedLabels = false;
  std::map<int, int> UploadedLayers;
  vtkIdType MemorySize = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationMask.h
