/**
 * @class   vtkPreIntegrationMultiVolume
 * @brief   The per-port state of vtkPreIntegratedVolumeMapper with a vtkMultiVolume
 *          (private helper): each port's validated input, volume texture, table, matrices.
 *
 * VTK 9.1's rule (vtkOpenGLGPUVolumeRayCastMapper, ShadingMultipleInputs): the ports' data
 * drawn along the same rays through the union of their boxes, each with the vtkVolume
 * registered on its port in the vtkMultiVolume (its property, matrix, transfer functions,
 * unit distance, scalar range), one component per port, composite only. Here every port has
 * its own pre-integration table and 3D texture (or a channel of one shared with up to three
 * ports on its grid: vtkPreIntegrationMultiVolumeChannels; or, beyond one texture, a texture
 * per brick, each brick an entry of its own: vtkPreIntegrationMultiVolumeBricks); the slabs of one lattice through
 * the union box are cut per port at its own box, and the ports' slabs combine as media sharing
 * space (docs/mapper.md "Intersecting volumes"): optical depths add, colours weighted by them.
 *
 * Empty-space skipping is vtkPreIntegrationMultiVolumeSpace's (the sub-box) and
 * vtkPreIntegrationMultiVolumeBounds' (per-pixel ray bounds).
 *
 * Knows the GL objects it owns and the uniforms and shader text of its piece; nothing of the
 * passes, the accumulation target or the slicing.
 */
#ifndef vtkPreIntegrationMultiVolume_h
#define vtkPreIntegrationMultiVolume_h

#include "vtkNew.h"
#include "vtkPreIntegrationSlabShaders.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

class vtkDataArray;
class vtkImageData;
class vtkMatrix4x4;
class vtkMultiVolume;
class vtkOpenGLRenderWindow;
class vtkPreIntegratedVolumeMapper;
class vtkObject;
class vtkPreIntegrationMultiVolumeChannels;
class vtkPreIntegrationTable;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;
class vtkVolume;
class vtkVolumeProperty;
class vtkWindow;
struct vtkPreIntegrationFrame;

class vtkPreIntegrationMultiVolume
{
public:
  vtkPreIntegrationMultiVolume();
  ~vtkPreIntegrationMultiVolume();

  /** One port's input and the frame's matrices for it. */
  struct Port
  {
    int Index = 0; // the mapper's input port
    vtkVolume* Volume = nullptr;
    vtkImageData* Image = nullptr;
    vtkDataArray* Scalars = nullptr;
    vtkVolumeProperty* Property = nullptr;
    bool Cells = false;
    int Extent[6] = { 0, 0, 0, 0, 0, 0 };
    int TextureSize[3] = { 1, 1, 1 };
    float ToTexture[16];   // union-box texture -> this port's texture coordinates (GL order)
    float BoxLo[3], BoxHi[3]; // the port's box in its texture coordinates
    float ScaleBias[2] = { 1.0f, 0.0f }; // texel value -> table coordinate
    bool Shade = false;           // lit by its property (after PrepareShading)
    bool GradientOpacity = false; // weighted by its gradient opacity
    // Packed with other ports on its grid (vtkPreIntegrationMultiVolumeChannels, after
    // Update): the place in GetPorts() of its group's first port (-1: its own texture)
    // and its channel there.
    int Source = -1;
    int Channel = 0;
    // A port beyond one 3D texture (GL_MAX_3D_TEXTURE_SIZE or MaximumBrickSize along an
    // axis) is drawn as one entry per brick (vtkPreIntegrationMultiVolumeBricks): Brick its
    // brick (-1: the whole port in one texture), its texels (ghosts included, [lo, hi] of
    // the whole texture) and its own box (index intervals from the extent's start). The
    // fields above stay the whole port's.
    int Brick = -1;
    int BrickTexels[6] = { 0, 0, 0, 0, 0, 0 };
    int BrickOwned[6] = { 0, 0, 0, 0, 0, 0 };
  };

  /**
   * The mapper's ports (vtkGPUVolumeRayCastMapper::Ports) with the volumes of mv: each
   * input updated and checked (image data, one-component scalars, a volume with a property
   * and scalar opacity); false with error (nothing to draw) otherwise. Forgets the state of
   * the ports no longer there (released in win).
   */
  struct Selection // the mapper's scalar selection (vtkAbstractMapper::GetScalars)
  {
    int ScalarMode = 0;
    int ArrayAccessMode = 0;
    int ArrayId = -1;
    const char* ArrayName = nullptr;
  };
  bool Validate(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
    vtkMultiVolume* mv, const std::vector<int>& ports, const Selection& sel, std::string& error);
  /** Port p's index -> world: its volume's matrix times its image's index -> physical. */
  static void IndexToWorld(const Port& p, vtkMatrix4x4* out);
  /** Port p's box in index space (as the single volume's) and its texel-centre offset
   * (0.5, or 0 along a thick axis of cell data). */
  static void IndexBox(const Port& p, double lo[3], double hi[3], double offset[3]);
  /** The ports validated, in port order (a port in bricks: an entry per brick). */
  std::vector<Port>& GetPorts() { return this->Ports; }
  const std::vector<Port>& GetPorts() const { return this->Ports; }

  /**
   * Uploads the ports' textures that changed (uploads counts them) and makes their tables
   * for slabs of distance (pre-integrated), the table filter settings of proto; false with
   * error on failure.
   */
  bool Update(vtkOpenGLRenderWindow* win, bool promote8Bit, vtkPreIntegrationTable* proto,
    double distance, int& uploads, int& tableUploads, std::string& error);

  /** The union of the ports' boxes in world coordinates (after Validate). */
  void GetWorldBounds(double bounds[6]) const;
  /** The smallest voxel edge of the ports in world units (0 for none). */
  double GetSmallestVoxel() const;
  /** Sets each port's ToTexture from the union box's texture -> world matrix. */
  void SetMatrices(vtkMatrix4x4* unionTexToWorld);
  /** The union box's texture -> world matrix (SetMatrices'). */
  vtkMatrix4x4* GetUnionTexToWorld() const { return this->UnionTexToWorld; }
  /**
   * Each port's shading (vtkPreIntegrationShading, in the port's own frame: its gradient
   * texture, lights, material, gradient opacity) for the union frame (after Update and
   * SetMatrices); false with error.
   */
  bool PrepareShading(vtkObject* owner, vtkOpenGLRenderWindow* win, vtkRenderer* ren,
    const vtkPreIntegrationFrame& frame, std::string& error);
  /** The variant's ports, their shading and the lights' model (after PrepareShading). */
  void Configure(vtkPreIntegrationSlabShaders::Variant& v) const;

  /** The volume texture port i (its place in GetPorts()) reads (its group's if packed). */
  vtkTextureObject* VolumeTexture(int i) const;
  /** Binds the textures (one unit each) / frees their units. */
  void Activate();
  void Deactivate();
  /** The piece's uniforms. */
  void SetUniforms(vtkShaderProgram* program) const;
  /** The fragment shader's declarations for v's ports (the piece, its per-port part for
   * each, the shading piece for each port lit). */
  static std::string Declarations(const vtkPreIntegrationSlabShaders::Variant& v);
  /** Texture units the piece needs (after PrepareShading). */
  int TextureUnits() const;

  /** Bytes of the ports' volume textures, and of their tables. */
  vtkIdType GetVolumeMemorySize() const;
  vtkIdType GetTableMemorySize() const;
  /** Bytes of the ports' gradient textures (shading). */
  vtkIdType GetGradientMemorySize() const;
  /** Frees every port's GL objects (win current) / forgets them without a GL call. */
  void Release(vtkWindow* win);
  void Drop();

private:
  vtkPreIntegrationMultiVolume(const vtkPreIntegrationMultiVolume&) = delete;
  void operator=(const vtkPreIntegrationMultiVolume&) = delete;

  // Plans the ports' bricks and makes this->Ports their entries (Validate's end).
  bool PlanBricks(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
    std::string& error);

  struct State; // a port's texture, table filter and table textures, kept between frames
  // Entry p's (a brick's) shading: its texture frame own, the bricks' gradient textures.
  bool SetBrickShading(vtkOpenGLRenderWindow* win, const Port& p, State& s,
    const vtkPreIntegrationFrame& own, std::string& error);
  // Uploads port p's bricks when its scalars changed (Update, at its first brick).
  bool UploadBricks(vtkOpenGLRenderWindow* win, const Port& p, State& s, bool promote,
    int& uploads, std::string& error);
  std::map<int, std::unique_ptr<State>> States;
  std::vector<Port> Ports;
  vtkNew<vtkMatrix4x4> UnionTexToWorld; // SetMatrices'
  std::unique_ptr<vtkPreIntegrationMultiVolumeChannels> Channels; // same-grid ports packed
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationMultiVolume.h
