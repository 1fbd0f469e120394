/**
 * @class   vtkPreIntegrationGradientTexture
 * @brief   The scalar gradient of a volume as a 3D RGB16F texture, computed on the CPU
 *          as VTK 9.1's ray caster computes it per sample (private helper).
 *
 * Per texel and axis k: g_k = (F(i + 1) - F(i - 1)) / 2 * h_k * a / s_k, clamped to the
 * edge (F(-1) = F(0)), with h_k = n_k / (n_k - 1) (VTK samples at +-1/(n-1) in texture
 * coordinates whose texel is 1/n) and a / s_k the mean spacing over the axis' spacing:
 * scalar units per average voxel edge, VTK's gradient-opacity magnitude. Trilinear
 * interpolation of this grid difference reproduces VTK's on-the-fly difference of the
 * interpolated scalar (up to the h_k != 1 offset: the difference over 2 h voxels is taken
 * as h times the one over 2). Stored divided by Scale = a quarter of the data range, so
 * |g| is VTK's clamped coordinate before the clamp. An axis one texel thick has g = 0.
 * Half floats: 11 significant bits, far below what an 8-bit image shows in a normal.
 *
 * Knows nothing of the vtkVolumeProperty, the lights or how the texture is sampled.
 */
#ifndef vtkPreIntegrationGradientTexture_h
#define vtkPreIntegrationGradientTexture_h

#include "vtkSmartPointer.h"
#include "vtkTimeStamp.h"
#include "vtkType.h"

#include <string>

class vtkDataArray;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class vtkPreIntegrationGradientTexture
{
public:
  vtkPreIntegrationGradientTexture();
  ~vtkPreIntegrationGradientTexture();

  /**
   * Computes and uploads the gradient of component `component` of scalars (dims[0] *
   * dims[1] * dims[2] tuples, x fastest; spacing per axis; range: the gradient is stored
   * in units of a quarter of its width, the finite range of that component for VTK's
   * rule), unless the same array and component, unchanged, with the same dims, spacing
   * and range is uploaded already. False with error on failure.
   */
  bool Update(vtkOpenGLRenderWindow* window, vtkDataArray* scalars, const int dims[3],
    const double spacing[3], const double range[2], std::string& error, int component = 0);
  /**
   * The same gradient for the texels [texels[0], texels[1]] x ... only (a brick of a
   * volume in bricks, vtkPreIntegrationVolumeBricks): each texel's difference is the whole
   * volume's (its neighbours read beyond the block, clamped to the volume's edges), always
   * computed and uploaded.
   */
  bool UpdateBlock(vtkOpenGLRenderWindow* window, vtkDataArray* scalars, const int dims[3],
    const int texels[6], const double spacing[3], const double range[2], std::string& error,
    int component = 0);

  vtkTextureObject* GetTexture() const { return this->Texture; }
  /** The stored gradient times Scale is in scalar units per average voxel edge. */
  double GetScale() const { return this->Scale; }
  /** Bytes of the texture (0 when none). */
  vtkIdType GetMemorySize() const { return this->MemorySize; }
  /** How many times the gradient was computed and uploaded. */
  int GetUploadCount() const { return this->UploadCount; }

  void ReleaseGraphicsResources(vtkWindow* window);
  /** Forgets the texture without a GL call (its window is gone). */
  void Drop();

private:
  vtkPreIntegrationGradientTexture(const vtkPreIntegrationGradientTexture&) = delete;
  void operator=(const vtkPreIntegrationGradientTexture&) = delete;

  vtkSmartPointer<vtkTextureObject> Texture;
  vtkDataArray* Array = nullptr; // what the texture holds
  int Component = 0;             // of Array
  int Dims[3] = { 0, 0, 0 };
  double Spacing[3] = { 0, 0, 0 };
  double Range[2] = { 0, 0 };
  vtkTimeStamp UploadTime;
  double Scale = 1.0;
  vtkIdType MemorySize = 0;
  int UploadCount = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationGradientTexture.h
