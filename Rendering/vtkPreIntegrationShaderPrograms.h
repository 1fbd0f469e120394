/**
 * @class   vtkPreIntegrationShaderPrograms
 * @brief   A small cache of compiled shader programs, least recently used evicted and
 *          released (private helper of vtkPreIntegratedVolumeMapper's slab passes).
 *
 * The slab passes compose one program per combination of what changes their code (pass,
 * classification, blend mode, shading and lights, cropping, clipping, samples per slab,
 * projection, opaque geometry, bricks: vtkPreIntegrationSlabShaders). The window's
 * vtkOpenGLShaderCache keeps every program it ever compiled until the window releases its
 * resources; a user who changes those settings frame after frame would fill it with
 * programs (llvmpipe: about 2 MB each) for the window's lifetime. The programs are kept
 * here instead, at most GetCapacity() of them: a program used again is found by its
 * source, one beyond the capacity (the least recently used) is released
 * (vtkShaderProgram::ReleaseGraphicsResources) and deleted. Programs are compiled and
 * bound through the window's cache (its "System" and "Output" declarations and its
 * record of the bound program), not stored in it.
 *
 * Knows nothing of what the programs draw, and nothing of the window's lifetime (the
 * mapper calls Release or Drop in the right context).
 */
#ifndef vtkPreIntegrationShaderPrograms_h
#define vtkPreIntegrationShaderPrograms_h

#include "vtkSmartPointer.h"

#include <cstddef>
#include <list>
#include <string>

class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkWindow;

class vtkPreIntegrationShaderPrograms
{
public:
  /**
   * Programs kept: a frame uses at most 3 (entry, slices, exit), so 8 states of the
   * settings alternated (an interactive and a still render, a few blend modes) compile
   * nothing; each costs llvmpipe about 2 MB.
   */
  static constexpr int DefaultCapacity = 24;

  vtkPreIntegrationShaderPrograms();
  ~vtkPreIntegrationShaderPrograms();

  /**
   * The program of the vertex and fragment source (with the cache's "//VTK::System::Dec"
   * and "//VTK::Output::Dec" tags), compiled the first time, and bound; nullptr on
   * failure (the compiler's errors reported by VTK). The window's context is current.
   */
  vtkShaderProgram* Ready(vtkOpenGLRenderWindow* win, const std::string& vs, const std::string& fs);

  /** At most this many programs are kept (at least 1; beyond it released at the next Ready). */
  void SetCapacity(int capacity);
  int GetCapacity() const { return this->Capacity; }
  /** Programs kept now. */
  int GetNumberOfPrograms() const { return static_cast<int>(this->Entries.size()); }
  /** Programs compiled so far (each program kept or evicted counts once). */
  int GetCompileCount() const { return this->Compiles; }

  /** Releases and deletes every program (win's context is current). */
  void Release(vtkWindow* win);
  /** Forgets every program without a GL call (their context is gone). */
  void Drop();

private:
  vtkPreIntegrationShaderPrograms(const vtkPreIntegrationShaderPrograms&) = delete;
  void operator=(const vtkPreIntegrationShaderPrograms&) = delete;

  struct Entry
  {
    size_t Hash = 0;
    std::string Vertex, Fragment; // as given (before the System and Output declarations)
    vtkSmartPointer<vtkShaderProgram> Program;
  };
  // Releases the least recently used programs beyond count.
  void Trim(vtkWindow* win, size_t count);
  // A compiled, bound program of the sources; nullptr on failure.
  vtkSmartPointer<vtkShaderProgram> Compile(
    vtkOpenGLRenderWindow* win, const std::string& vs, const std::string& fs);

  std::list<Entry> Entries; // most recently used first
  int Capacity = DefaultCapacity;
  int Compiles = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationShaderPrograms.h
