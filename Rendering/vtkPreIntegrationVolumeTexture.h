/**
 * @class   vtkPreIntegrationVolumeTexture
 * @brief   Uploads one scalar component as a 3D texture in its own type (private helper).
 *
 * unsigned/signed char and unsigned/signed short become normalised R8 / R8_SNORM / R16 /
 * R16_SNORM textures, float becomes R32F; other types are converted to float (the caller
 * is told, to warn). With promote8Bit, 8-bit scalars are uploaded as 16-bit with the same
 * normalised values (257 c unsigned; 256 c signed, exact but for -128, read as -127.996): Mesa's llvmpipe filters 8-bit
 * textures only to whole scalar units, which caps the quality of sharp transfer functions.
 * Signed normalised formats read their most negative value as -1 (-128 as -127 in R8_SNORM,
 * -32768 as -32767 in R16_SNORM).
 * A texel value v read by texture() is the scalar v * GetValueScale().
 * Non-finite values are refused. The range of the finite scalars is recorded.
 * UploadComponents (vtkPreIntegrationVolumeTextureComponents.cxx) uploads 2 to 4
 * components of a multi-component array instead, each normalised to its own range in a
 * 16-bit channel (independent components mixed in the slabs).
 *
 * Knows nothing of the vtkVolumeProperty nor of how the texture is sampled.
 */
#ifndef vtkPreIntegrationVolumeTexture_h
#define vtkPreIntegrationVolumeTexture_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>

class vtkDataArray;
class vtkPreIntegrationComponentRanges;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class vtkPreIntegrationVolumeTexture
{
public:
  vtkPreIntegrationVolumeTexture();
  ~vtkPreIntegrationVolumeTexture();

  /**
   * Uploads component 0 of scalars (dims[0] * dims[1] * dims[2] tuples, x fastest).
   * On failure returns false and sets error; converted is set when the data had to be
   * converted to float.
   */
  bool Upload(vtkOpenGLRenderWindow* window, vtkDataArray* scalars, const int dims[3],
    bool promote8Bit, std::string& error, bool& converted);

  /**
   * Uploads the n (2 to 4) components listed of scalars as the n channels of a 16-bit
   * normalised texture: channel k holds (v - lo_k) / (hi_k - lo_k) of component
   * components[k], [lo_k, hi_k] its finite range (+-0.5 around a constant one), which
   * GetComponentRange(k) returns; ranges set in fixed (if any) replace the data's.
   * Non-finite values are refused.
   */
  bool UploadComponents(vtkOpenGLRenderWindow* window, vtkDataArray* scalars,
    const int dims[3], const int* components, int n, std::string& error,
    const vtkPreIntegrationComponentRanges* fixed = nullptr);
  /**
   * Uploads 4 dependent components (RGBA) as VTK 9.1's GPU ray caster's shader sees them
   * (shared/MULTICOMPONENT.md 2.2): unsigned char and short normalised by the type's
   * maximum (16-bit channels), float as it is, signed 8/16-bit by theirs, the larger types
   * (int, long, double, ...) normalised per component to their ranges (float channels).
   * GetComponentRange(k) returns each component's finite range (or the one set in fixed).
   */
  bool UploadRGBA(vtkOpenGLRenderWindow* window, vtkDataArray* scalars, const int dims[3],
    std::string& error, const vtkPreIntegrationComponentRanges* fixed = nullptr);
  /** Bytes a channel of UploadComponents (rgba: UploadRGBA) takes for data of vtkType. */
  static int ChannelBytes(int vtkType, bool rgba);
  /** Data units per texel unit of channel k (a texel value t reads the value t times it
   * plus an offset): GetValueScale() for one component, the channel's range for
   * UploadComponents, UploadRGBA's normalisation (255 for unsigned char, ...). */
  double GetChannelScale(int k) const { return this->ChannelScale[k]; }
  /** The range of channel k after UploadComponents. */
  const double* GetComponentRange(int k) const { return this->ComponentRanges[k]; }
  /** The channels held: 1, or n after UploadComponents. */
  int GetNumberOfChannels() const { return this->Channels; }

  vtkTextureObject* GetTexture() const { return this->Texture; }
  double GetValueScale() const { return this->ValueScale; }
  const double* GetScalarRange() const { return this->Range; }
  /** The type of the scalar values held: the input's, or float when converted. */
  int GetScalarType() const { return this->ScalarType; }
  /** Bytes of the texture (0 when none). */
  vtkIdType GetMemorySize() const { return this->MemorySize; }

  void ReleaseGraphicsResources(vtkWindow* window);
  /** Forgets the texture without a GL call (its window is gone, and its name with it). */
  void Drop();

private:
  vtkPreIntegrationVolumeTexture(const vtkPreIntegrationVolumeTexture&) = delete;
  void operator=(const vtkPreIntegrationVolumeTexture&) = delete;

  // The texture object set up for data of GL type and formats (ready to upload).
  void Prepare(vtkOpenGLRenderWindow* window, unsigned int internal, unsigned int format,
    unsigned int type);
  bool Create(vtkOpenGLRenderWindow* window, const int dims[3], int channels, int vtkType,
    void* data, std::string& error);
  // Writes the contiguous data (widened by widen when not 0) into the texture of dims.
  bool Write(vtkOpenGLRenderWindow* window, const int dims[3], vtkDataArray* data, int widen,
    unsigned int type, std::string& error);

  vtkSmartPointer<vtkTextureObject> Texture;
  double ComponentRanges[4][2] = {};
  double ChannelScale[4] = { 1, 1, 1, 1 };
  int Channels = 1;
  double ValueScale = 1.0;
  double Range[2] = { 0.0, 1.0 };
  int ScalarType = VTK_VOID;
  vtkIdType MemorySize = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationVolumeTexture.h
