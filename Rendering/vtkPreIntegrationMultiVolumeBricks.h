/**
 * @class   vtkPreIntegrationMultiVolumeBricks
 * @brief   A vtkMultiVolume port beyond one 3D texture, drawn as one entry per brick
 *          (private helper of vtkPreIntegrationMultiVolume).
 *
 * A port whose texture would exceed the per-axis limit (GL_MAX_3D_TEXTURE_SIZE, or the
 * mapper's MaximumBrickSize when set) is cut as a single volume is
 * (vtkPreIntegrationVolumeBricks: bricks sharing their boundary plane, ghost texels beyond
 * it), and each brick becomes an entry of the multi-volume's ports with the port's
 * property, table and matrix, its own texture, and its own box: the part of the port it
 * owns. The shader cuts every slab at each entry's box, so a slab crossing a brick
 * boundary is the two bricks' parts, combined as the media of one sub-slab (the ordering
 * within a sub-slab is the only approximation, docs/mapper.md "Intersecting volumes").
 * Every brick stays resident (no streaming for ports).
 *
 * CPU only: knows the plan and the matrices, no GL object.
 */
#ifndef vtkPreIntegrationMultiVolumeBricks_h
#define vtkPreIntegrationMultiVolumeBricks_h

#include "vtkPreIntegrationMultiVolume.h"

#include <string>
#include <vector>

class vtkMatrix4x4;
class vtkPreIntegrationVolumeBricks;
struct vtkPreIntegrationInputInfo;

class vtkPreIntegrationMultiVolumeBricks
{
public:
  using Port = vtkPreIntegrationMultiVolume::Port;

  /**
   * Plans port p's bricks in bricks for the per-axis limit maxAxis, again only when key
   * (the port's size, cells, limit and texel bytes) changed: then changed is true. Returns
   * the number of bricks (1: one texture), 0 with error when no plan fits.
   */
  static int Plan(const Port& p, int maxAxis, int texelBytes, vtkPreIntegrationVolumeBricks& bricks,
    std::vector<long long>& key, bool& changed, std::string& error);
  /** Appends p's entries to out: p itself (one texture), or one per brick of bricks. */
  static void Expand(const Port& p, int count, const vtkPreIntegrationVolumeBricks& bricks,
    std::vector<Port>& out);
  /**
   * Entry p's index -> texture matrix (of its brick's texture, or of the port's) and its
   * box in those texture coordinates (its brick's own part, or the port's box).
   */
  static void TextureFrame(const Port& p, vtkMatrix4x4* indexToTex, float lo[3], float hi[3]);
  /** Port p as the single volume's input (the whole port, composite). */
  static vtkPreIntegrationInputInfo InputInfo(const Port& p);
  /** The texels per axis of entry p's texture. */
  static void TexelCount(const Port& p, int size[3]);
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationMultiVolumeBricks.h
