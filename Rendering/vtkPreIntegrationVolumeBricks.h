/**
 * @class   vtkPreIntegrationVolumeBricks
 * @brief   A volume too large for one 3D texture, cut into bricks, each its own texture
 *          (private helper of vtkPreIntegratedVolumeMapper).
 *
 * Plan cuts the texel grid into a grid of bricks (more pieces along the axis whose brick
 * is largest, until every brick fits the per-axis texture limit and the memory budget of
 * one texture). Neighbouring bricks share their boundary plane of points (for cell data,
 * the boundary between two cells), and each brick's texture holds eight ghost layers of
 * texels beyond it on every inner side (trilinear interpolation needs one; a slab starting
 * in the brick reads its samples up to a slab further), so that a brick's texture
 * reads what the whole texture would wherever its slabs reach. Upload copies each brick's
 * texels (ghosts included) and uploads them as a vtkPreIntegrationVolumeTexture;
 * UpdateGradients makes a gradient texture per brick (shading). The scalar range and
 * value scale are the whole volume's (the union of the bricks'), so that a texel reads
 * the same scalar as in one texture. Order gives the bricks front to back for a frame
 * (along every ray from the eye, or along the view direction in parallel projection, the
 * brick grid's index distance from the eye's brick never decreases). MakeFrame gives the
 * frame of one brick in its texture coordinates: continuous (Continuous: the slabs reach
 * at most the ghosts) on the whole box's slice lattice and clamp, its part of the box to
 * slice and of the entry surface to draw; otherwise with its own box and entry surface,
 * on the world-anchored lattice (every brick cuts the same planes).
 *
 * Streaming: with a resident budget smaller than all the bricks (SetResidentBudget),
 * MakeResident uploads a brick again when it is drawn and releases the most recently
 * drawn others first (the bricks are drawn in nearly the same order every frame); one
 * brick stays resident even when it alone exceeds the budget, and its gradient texture
 * follows it. Without a budget every brick stays resident.
 *
 * Knows nothing of the vtkVolumeProperty, of the passes that draw a brick, nor of the
 * window's lifetime (the mapper calls ReleaseGraphicsResources or Drop in the right
 * context).
 */
#ifndef vtkPreIntegrationVolumeBricks_h
#define vtkPreIntegrationVolumeBricks_h

#include "vtkPreIntegrationComponentRanges.h"
#include "vtkPreIntegrationGradientTexture.h"
#include "vtkPreIntegrationVolumeTexture.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <memory>
#include <string>
#include <vector>

class vtkDataArray;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;
struct vtkPreIntegrationFrame;
struct vtkPreIntegrationInputInfo;

class vtkPreIntegrationVolumeBricks
{
public:
  vtkPreIntegrationVolumeBricks();
  ~vtkPreIntegrationVolumeBricks();

  /** The fewest index intervals a brick keeps along an axis that is cut. */
  static constexpr int MinimumBrickIntervals = 8;
  /** The most bricks a volume is cut into. */
  static constexpr int MaximumBricks = 4096;

  /** Bytes per texel of the volume texture of scalars of vtkType (see Upload). */
  static int TexelBytes(int vtkType, bool promote8Bit);

  /**
   * Plans the bricks of the input (its texture size, extent, point or cell data) for a
   * per-axis texture limit maxAxis and a budget of maxBytes per texture, with texelBytes
   * per texel. Returns the number of bricks (1: the volume fits one texture), or 0 with
   * error when no brick of at least MinimumBrickIntervals per cut axis fits. Keeps the
   * plan (and releases nothing).
   */
  int Plan(const vtkPreIntegrationInputInfo& info, int maxAxis, vtkIdType maxBytes,
    int texelBytes, std::string& error);

  /**
   * Uploads every planned brick (more than one planned). False with error on failure (the
   * textures made are then released); converted as vtkPreIntegrationVolumeTexture's.
   */
  bool Upload(vtkOpenGLRenderWindow* window, vtkDataArray* scalars, bool promote8Bit,
    std::string& error, bool& converted);
  /**
   * Uploads every planned brick as vtkPreIntegrationVolumeTexture::UploadComponents'
   * channels (components[0 .. n-1], n 2 to 4) or, with rgba, UploadRGBA's, each normalised
   * over the whole volume's ranges (those set in fixed, else the data's finite ones), so
   * that a brick's texel reads what one texture's would; GetComponentRange(k) returns
   * them. False with error on failure (the textures made are then released).
   */
  bool UploadChannels(vtkOpenGLRenderWindow* window, vtkDataArray* scalars,
    const int* components, int n, bool rgba, const vtkPreIntegrationComponentRanges* fixed,
    std::string& error);
  /** Brick i's texture object (after UploadChannels its channel ranges are the whole
   * volume's, resident or not). */
  const vtkPreIntegrationVolumeTexture& GetBrickTexture(int i) const { return *this->Textures[i]; }

  /**
   * Bytes of volume and gradient textures that may be resident at once (0: no limit).
   * Upload and MakeResident keep to it; a brick beyond it is uploaded when drawn.
   */
  void SetResidentBudget(vtkIdType bytes) { this->ResidentBudget = bytes; }
  /** Whether the bricks' volume textures (and gradient textures, with gradients) exceed
   * the budget: drawn by streaming. */
  bool IsStreaming(bool gradients) const;
  /**
   * Makes brick i's texture, and its gradient texture when gradients (after
   * UpdateGradients), resident: uploaded again from scalars (the array Upload had) when
   * streaming released them, releasing the most recently drawn other bricks first
   * while the budget would be exceeded. False with error on failure.
   */
  bool MakeResident(vtkOpenGLRenderWindow* window, int i, vtkDataArray* scalars,
    bool gradients, std::string& error);
  /** Brick textures uploaded (first uploads and streamed ones) since the last call. */
  int TakeUploadCount();
  /** The largest resident bytes (volume and gradient textures) since the last call, or
   * now when larger. */
  vtkIdType TakePeakResidentBytes();

  /** The bricks uploaded (0 when none). */
  int GetNumberOfBricks() const { return static_cast<int>(this->Textures.size()); }
  /** The texels of brick i, ghosts included, as an extent of the input's points (cells). */
  void GetBrickExtent(int i, int extent[6]) const;
  /** The same texels as [lo, hi] per axis of the whole volume's texture. */
  void GetBrickTexels(int i, int texels[6]) const;
  /** Brick i's own box (no ghosts): index intervals [lo, hi] from the extent's start. */
  void GetBrickOwned(int i, int owned[6]) const;
  /** Bytes per texel of the planned textures; the resident budget (0: none). */
  int GetTexelBytes() const { return this->TexelSize; }
  vtkIdType GetResidentBudget() const { return this->ResidentBudget; }
  /** Bytes of brick i's texture (when resident). */
  vtkIdType GetBrickMemorySize(int i) const;
  /** Bytes of the bricks' resident textures. */
  vtkIdType GetMemorySize() const;
  vtkTextureObject* GetTexture(int i) const;
  /** The whole volume's, as vtkPreIntegrationVolumeTexture's of one texture. */
  double GetValueScale() const { return this->ValueScale; }
  const double* GetScalarRange() const { return this->Range; }
  int GetScalarType() const { return this->ScalarType; }

  /**
   * The gradient texture of each brick (vtkPreIntegrationGradientTexture::UpdateBlock:
   * the whole volume's differences at its texels), made when missing or when the
   * scalars, spacing or range changed. False with error on failure.
   */
  bool UpdateGradients(vtkOpenGLRenderWindow* window, vtkDataArray* scalars,
    const double spacing[3], const double range[2], std::string& error);
  /**
   * The same for n channels (1 to 4, several components): a gradient texture per brick
   * and channel, channel k the gradient of component components[k] over ranges[k].
   */
  bool UpdateGradients(vtkOpenGLRenderWindow* window, vtkDataArray* scalars,
    const double spacing[3], const int* components, const double (*ranges)[2], int n,
    std::string& error);
  /** Brick i's gradient texture of channel k (nullptr when none is resident). */
  vtkTextureObject* GetGradientTexture(int i, int k = 0) const;
  /** Bytes of the bricks' gradient textures; how many were computed and uploaded. */
  vtkIdType GetGradientMemorySize() const;
  int GetGradientUploadCount() const { return this->GradientUploads; }

  /** The uploaded bricks, nearest first, for frame. */
  std::vector<int> Order(const vtkPreIntegrationFrame& frame) const;
  /**
   * Whether every slab of frame whose front lies in a brick reads its samples within the
   * brick's ghost texels (a slab moves at most 7 voxels along a cut axis, 6.5 for cell
   * data): then the bricks draw the same slabs as one texture would (MakeFrame).
   */
  bool Continuous(const vtkPreIntegrationFrame& frame) const;
  /**
   * Brick i's frame: frame's, in the brick's texture coordinates (eye -> texture, box,
   * clipping and cropping planes), and its part of the (cropped) box in index
   * coordinates, [subLo, subHi]: the part to slice. Continuous: the box and the slice
   * lattice stay the whole volume's (the slabs are clamped at its box, not the brick's)
   * and the entry pass keeps the whole box's entry surface where it lies in the brick
   * (frame.Owned). Otherwise the slabs are cut at the brick's box: its corners and box,
   * the world slice lattice (so that every brick cuts the same planes), the entry
   * surface its own. False when the brick lies outside the (cropped) box.
   */
  bool MakeFrame(const vtkPreIntegrationFrame& frame, int i, bool continuous,
    vtkPreIntegrationFrame& out, double subLo[3], double subHi[3]) const;

  void ReleaseGraphicsResources(vtkWindow* window);
  /** Forgets the textures without a GL call (their window is gone). */
  void Drop();

private:
  vtkPreIntegrationVolumeBricks(const vtkPreIntegrationVolumeBricks&) = delete;
  void operator=(const vtkPreIntegrationVolumeBricks&) = delete;

  struct Brick
  {
    int Grid[3];   // its place in the brick grid
    int Owned[6];  // its box: index intervals [lo, hi] from the extent's start, per axis
    int Texels[6]; // its texels, ghosts included: [lo, hi] in the whole texture, per axis
  };
  // The texels of one piece of an axis cut into n pieces.
  void Piece(int axis, int piece, int n, int owned[2], int texels[2]) const;
  // Uploads every brick (Upload's or UploadChannels' way).
  bool UploadAll(vtkOpenGLRenderWindow* window, vtkDataArray* scalars, std::string& error,
    bool& converted);
  // Uploads brick i's texels into Textures[i].
  bool UploadBrick(vtkOpenGLRenderWindow* window, int i, vtkDataArray* scalars,
    std::string& error, bool& converted);
  // Computes and uploads brick i's gradient texture (with the key of UpdateGradients).
  bool MakeGradient(vtkOpenGLRenderWindow* window, int i, vtkDataArray* scalars,
    std::string& error);
  // Releases the most recently drawn bricks other than keep while the resident bytes
  // plus need exceed the budget.
  void Evict(vtkWindow* window, int keep, vtkIdType need);
  vtkIdType ResidentBytes() const;
  vtkIdType TextureBytes(int i) const; // brick i's volume texture when resident
  vtkIdType GradientBytes(int i) const; // its gradient texture (6 bytes a texel)
  void ReleaseGradients(vtkWindow* window);

  std::vector<Brick> Bricks; // the plan
  int Pieces[3] = { 1, 1, 1 };
  int Size[3] = { 0, 0, 0 };     // texels per axis of the whole volume
  int Intervals[3] = { 0, 0, 0 }; // index intervals per axis (0: an axis one sample thick)
  int Extent[6] = { 0, 0, 0, 0, 0, 0 };
  bool Cells = false;
  std::vector<std::unique_ptr<vtkPreIntegrationVolumeTexture>> Textures; // uploaded
  // per brick and channel: brick i's channel k at i GradientChannels + k
  std::vector<std::unique_ptr<vtkPreIntegrationGradientTexture>> Gradients;
  int GradientChannels = 1;
  int GradientComponents[4] = { 0, 0, 0, 0 };
  vtkDataArray* GradientArray = nullptr; // what the gradients were made of
  vtkMTimeType GradientMTime = 0;
  std::vector<double> GradientKey; // spacing, then per channel its component and range
  int GradientUploads = 0;
  vtkIdType ResidentBudget = 0;
  int TexelSize = 1; // bytes per texel of the planned textures
  bool Promote = false;
  // UploadChannels': the channels' components (0: one scalar), RGBA, the whole ranges.
  int ChannelCount = 0;
  int ChannelComponents[4] = { 0, 1, 2, 3 };
  bool ChannelRGBA = false;
  vtkSmartPointer<vtkPreIntegrationComponentRanges> WholeRanges;
  std::vector<unsigned long> LastUse; // per brick, of UseClock
  unsigned long UseClock = 0;
  int Uploads = 0;
  vtkIdType PeakResident = 0;
  double ValueScale = 1.0;
  double Range[2] = { 0.0, 1.0 };
  int ScalarType = VTK_VOID;
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationVolumeBricks.h
