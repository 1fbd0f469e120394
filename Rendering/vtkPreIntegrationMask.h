/**
 * @file    vtkPreIntegrationMask.h
 * @brief   vtkPreIntegratedVolumeMapper's mask (private helper): a binary mask input as a
 *          3D texture, 255 where the mask's value is above 0, 0 elsewhere; one texture, or
 *          one per brick of a volume in bricks.
 *
 * VTK 9.1's GPU ray caster reads its mask with nearest interpolation at each sample's
 * texture coordinate and skips the samples where it is 0 or below
 * (vtkVolumeShaderComposer.h, BinaryMaskImplementation): along a ray the mask is
 * piecewise constant. The slab shaders read this texture with nearest filtering (MASK).
 * The mask must have the volume's texture size (its point or cell count per axis, as the
 * volume is uploaded): VTK stretches another size over the box without a word, which is
 * never what a user means. A label map (LabelMapMaskType) is uploaded as each voxel's
 * layer of the label tables (vtkPreIntegrationLabelMap: the layer of its value, 0 for a
 * value without functions of its own), so the shader reads the layer directly.
 *
 * A volume in bricks (vtkPreIntegrationVolumeBricks) has its mask cut into the same
 * bricks, ghost texels included, so that a brick's mask texture has the brick's texture
 * coordinates and size (the shaders read both alike). With a resident budget the mask's
 * bricks stream as the volume's do: MakeResident uploads brick i again when it is drawn,
 * releasing the most recently drawn others first while the budget would be exceeded
 * (the texels are kept on the CPU, a byte a voxel). Knows nothing of the
 * vtkVolumeProperty nor of how the texture is sampled.
 */
#ifndef vtkPreIntegrationMask_h
#define vtkPreIntegrationMask_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <array>
#include <map>
#include <string>
#include <vector>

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

  /** The texels of a brick, ghosts included: [lo, hi] per axis of the whole texture. */
  using Box = std::array<int, 6>;

  /**
   * Uploads mask's scalars (point or cell data as cells says, one component, size[3]
   * values) unless they are what is uploaded; false with error when they do not fit.
   * layers: nullptr for a binary mask (255 where above 0), else the label map's layer
   * of each label value (the value rounded; other nonzero values other, 0 the value 0
   * and below). bricks: empty for one texture of
   * the whole volume, else the volume's bricks (a texture each); budget: the bytes of
   * mask bricks that may be resident at once (0: all), the others uploaded when made
   * resident.
   */
  bool Update(vtkOpenGLRenderWindow* window, vtkImageData* mask, bool cells, const int size[3],
    const std::map<int, int>* layers, const std::vector<Box>& bricks, vtkIdType budget,
    std::string& error, int other = 0);

  /** Makes brick i's texture resident (streaming); false with error on failure. */
  bool MakeResident(vtkOpenGLRenderWindow* window, int i, std::string& error);

  /** The texture (of brick i, in bricks); nullptr when none is resident. */
  vtkTextureObject* GetTexture(int i = 0) const;
  /** Bytes of the resident textures (0 when none). */
  vtkIdType GetMemorySize() const;
  /** Mask bricks uploaded since the last call (first uploads and streamed ones). */
  int TakeUploadCount();

  void ReleaseGraphicsResources(vtkWindow* window);
  /** Forgets the textures without a GL call (their window is gone). */
  void Drop();

private:
  vtkPreIntegrationMask(const vtkPreIntegrationMask&) = delete;
  void operator=(const vtkPreIntegrationMask&) = delete;

  // The texels of box (the whole volume: Size) uploaded as texture i.
  bool UploadBox(vtkOpenGLRenderWindow* window, int i, std::string& error);
  vtkIdType BoxBytes(int i) const;
  void Forget(); // the upload's key

  std::vector<vtkSmartPointer<vtkTextureObject>> Textures; // one, or one per brick
  std::vector<Box> Boxes;                                   // their texels
  std::vector<unsigned char> Texels; // the whole volume's (kept while streaming)
  int Size[3] = { 0, 0, 0 };
  vtkIdType Budget = 0;
  std::vector<unsigned long> LastUse; // per brick, of UseClock
  unsigned long UseClock = 0;
  int Uploads = 0;
  vtkDataArray* Uploaded = nullptr;
  vtkMTimeType UploadedMTime = 0;
  bool UploadedLabels = false;
  std::map<int, int> UploadedLayers;
  int UploadedOther = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationMask.h
