/**
 * @class   vtkPreIntegrationMultiVolumeChannels
 * @brief   A vtkMultiVolume's ports on one grid packed as the channels of shared textures
 *          (vtkPreIntegratedVolumeMapper, private helper).
 *
 * Several ports on the same grid (microscopy channels as ports: the same size, cells or
 * points, index -> texture matrix, box and interpolation) are uploaded together, up to
 * four a texture, each normalised to its own range in a 16-bit channel
 * (vtkPreIntegrationVolumeTexture::UploadComponents), so that one fetch reads them all:
 * the shader piece reads a packed port through its group's first port (the same texture
 * and the same coordinates, one texture instruction). Only 8- and 16-bit integer scalars
 * are packed (exact in 16-bit channels); the others keep a texture each.
 *
 * Knows the ports (vtkPreIntegrationMultiVolume::Port) and textures; nothing of the
 * tables, the shaders' text or the passes.
 */
#ifndef vtkPreIntegrationMultiVolumeChannels_h
#define vtkPreIntegrationMultiVolumeChannels_h

#include "vtkPreIntegrationMultiVolume.h"
#include "vtkType.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

class vtkDataArray;
class vtkOpenGLRenderWindow;
class vtkPreIntegrationVolumeTexture;
class vtkWindow;

class vtkPreIntegrationMultiVolumeChannels
{
public:
  vtkPreIntegrationMultiVolumeChannels();
  ~vtkPreIntegrationMultiVolumeChannels();

  /**
   * Groups the ports (after SetMatrices: their ToTexture and boxes) and uploads each
   * group's texture whose arrays changed; sets each port's Source (its group's first
   * port's place in ports, -1 when not packed) and Channel. Frees the groups no longer
   * there. uploads counts the textures uploaded; false with error.
   */
  bool Update(vtkOpenGLRenderWindow* win, std::vector<vtkPreIntegrationMultiVolume::Port>& ports,
    int& uploads, std::string& error);

  /**
   * The texture of the group port i (its place in ports) is packed in (its range per
   * channel: GetComponentRange(Channel)); nullptr if none.
   */
  vtkPreIntegrationVolumeTexture* GetTexture(int i) const;

  /** Bytes of the groups' textures. */
  vtkIdType GetMemorySize() const;
  /** Frees the textures (win current) / forgets them without a GL call. */
  void Release(vtkWindow* win);
  void Drop();

private:
  vtkPreIntegrationMultiVolumeChannels(const vtkPreIntegrationMultiVolumeChannels&) = delete;
  void operator=(const vtkPreIntegrationMultiVolumeChannels&) = delete;

  struct Group;
  // By the arrays packed (in channel order), kept while they are.
  std::map<std::vector<vtkDataArray*>, std::unique_ptr<Group>> Groups;
  std::vector<Group*> PortGroups; // per port place, this frame (nullptr: not packed)
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationMultiVolumeChannels.h
