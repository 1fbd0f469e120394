/**
 * @class   vtkPreIntegrationTableTextures
 * @brief   Transfer-function textures made from vtkPreIntegrationTable (private helper).
 *
 * PreIntegrated mode uses the N x N table as an RGBA32F texture; PostClassification mode
 * uses its diagonal (slabs of constant scalar: VTK's opacity-corrected transfer function)
 * as an N x 1 texture. Entries (C, alpha) are stored as (C / alpha, -log2(1 - alpha)), the
 * slab's mean colour and optical depth, so that a slab of another length costs the shader
 * one exp2. Textures are cached per (mode, slab length), so switching between
 * the interactive and the still spacing recomputes nothing, and are dropped when any
 * other input of the table (property and its functions, scalar range, table settings)
 * changes. The table filter is the only place where the transfer-function math lives.
 * For shaded pre-integrated slabs an entry can also hold the front-weighted table
 * (vtkPreIntegrationTable::ComputeFrontWeighted) as a second N x N texture of fractions
 * (C_f / C per channel, A_f / alpha; 1/2 where C or alpha is 0): bounded, and kept as
 * they are when a slab of another length reuses the entry (the approximation made).
 *
 * Knows no transfer-function math itself and nothing of the slices that read the textures.
 */
#ifndef vtkPreIntegrationTableTextures_h
#define vtkPreIntegrationTableTextures_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkPreIntegrationTable;
class vtkTextureObject;
class vtkVolumeProperty;
class vtkWindow;

class vtkPreIntegrationTableTextures
{
public:
  struct Entry
  {
    vtkSmartPointer<vtkTextureObject> Texture;
    vtkSmartPointer<vtkTextureObject> FrontTexture; // with front only
    int Mode = 0;
    double Distance = 0.0;      // slab length of the table
    int Size = 0;               // N
    double Range[2] = { 0, 1 }; // scalar range covered by the table
  };

  vtkPreIntegrationTableTextures();
  ~vtkPreIntegrationTableTextures();

  /**
   * The texture for mode (0 pre-integrated, 1 post-classification) and slab length
   * distance: cached, or computed with table (whose input and property are set by the
   * caller) and uploaded, in which case uploaded is set. With front (pre-integrated mode
   * only) the entry has the front-weighted fractions too. nullptr with error on failure.
   */
  const Entry* Get(vtkOpenGLRenderWindow* window, vtkPreIntegrationTable* table, int mode,
    double distance, bool& uploaded, std::string& error, bool front = false);

  /**
   * Computes table (input and property set by the caller) for mode and slab length
   * distance and encodes it as the textures hold it (mean colour, optical depth: N x N
   * RGBA, or the diagonal N x 1 for post-classification) into encoded; e gets mode,
   * distance, size and range (no texture). False with error on failure.
   */
  static bool Encode(vtkPreIntegrationTable* table, int mode, double distance,
    std::vector<float>& encoded, Entry& e, std::string& error);

  /**
   * Makes proxy (the table filter's input) a two-point image of the data's type and range,
   * only when they change (new values in the same range keep the tables); a flat range
   * becomes [r - 0.5, r + 0.5] of float. dataType is the texture's scalar type.
   */
  static void UpdateRangeProxy(vtkImageData* proxy, const double range[2], int dataType);

  void ReleaseGraphicsResources(vtkWindow* window);
  /** Forgets the textures without a GL call (their window is gone). */
  void Drop()
  {
    this->Entries.clear();
    this->Spare.clear();
  }

  /** Bytes of the cached table textures. */
  vtkIdType GetMemorySize() const;

private:
  vtkPreIntegrationTableTextures(const vtkPreIntegrationTableTextures&) = delete;
  void operator=(const vtkPreIntegrationTableTextures&) = delete;

  struct Key
  {
    vtkVolumeProperty* Property = nullptr;
    vtkMTimeType PropertyMTime = 0;
    vtkMTimeType InputMTime = 0;
    int Method = 0;
    int TableSize = 0;
    vtkTypeBool UseInputRange = 0;
    double Range[2] = { 0, 0 };
    double Floor = 0.0;
    bool operator==(const Key& o) const;
  };

  // The textures of e (encoded from this->Encoded), added to the entries.
  const Entry* Make(vtkOpenGLRenderWindow* window, vtkPreIntegrationTable* table, int mode,
    Entry& e, bool& uploaded, std::string& error, bool front);
  void ReleaseSpares(vtkWindow* window);

  Key CurrentKey;
  std::vector<Entry> Entries;
  // The last key's textures until the new tables have taken what fits (then released).
  std::vector<vtkSmartPointer<vtkTextureObject>> Spare;
  std::vector<float> Encoded; // (kept: a table's worth of floats, for each change)
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationTableTextures.h
