// vtkPreIntegrationShaderPrograms: the slab passes' compiled programs, at most a capacity
// of them, the least recently used released and deleted. Compiled and bound through the
// window's shader cache, not kept in it. Knows nothing of what the programs draw.
#include "vtkPreIntegrationShaderPrograms.h"

#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkVersionMacros.h"

#include <algorithm>
#include <functional>

namespace
{
// The window cache's "System" and "Output" declarations (its protected
// ReplaceShaderValues: the GLSL version, precision, the fragment outputs) for a program
// that the cache does not keep. A new one per compile asks the current context's version.
class vtkPreIntegrationShaderDeclarations : public vtkOpenGLShaderCache
{
public:
  static vtkPreIntegrationShaderDeclarations* New();
  vtkTypeMacro(vtkPreIntegrationShaderDeclarations, vtkOpenGLShaderCache);
  unsigned int Declare(std::string& vs, std::string& fs)
  {
    std::string gs;
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0) // (tessellation shaders added)
    std::string tcs, tes;
    return this->ReplaceShaderValues(vs, fs, gs, tcs, tes);
#else
    return this->ReplaceShaderValues(vs, fs, gs);
#endif
  }

protected:
  vtkPreIntegrationShaderDeclarations() = default;
  ~vtkPreIntegrationShaderDeclarations() override = default;
};
vtkStandardNewMacro(vtkPreIntegrationShaderDeclarations);

size_t SourceHash(const std::string& vs, const std::string& fs)
{
  const std::hash<std::string> h;
  return h(vs) * 31u + h(fs);
}
}

//------------------------------------------------------------------------------
vtkPreIntegrationShaderPrograms::vtkPreIntegrationShaderPrograms() = default;

//------------------------------------------------------------------------------
vtkPreIntegrationShaderPrograms::~vtkPreIntegrationShaderPrograms() = default;

//------------------------------------------------------------------------------
vtkShaderProgram* vtkPreIntegrationShaderPrograms::Ready(
  vtkOpenGLRenderWindow* win, const std::string& vs, const std::string& fs)
{
  this->Trim(win, static_cast<size_t>(this->Capacity)); // a lowered capacity
  const size_t hash = SourceHash(vs, fs);
  for (auto it = this->Entries.begin(); it != this->Entries.end(); ++it)
  {
    if (it->Hash == hash && it->Fragment == fs && it->Vertex == vs)
    {
      this->Entries.splice(this->Entries.begin(), this->Entries, it); // most recent
      return win->GetShaderCache()->ReadyShaderProgram(it->Program);
    }
  }
  // Room first (Trim unbinds the bound program).
  this->Trim(win, static_cast<size_t>(this->Capacity - 1));
  vtkSmartPointer<vtkShaderProgram> program = this->Compile(win, vs, fs);
  if (!program)
  {
    return nullptr;
  }
  Entry e;
  e.Hash = hash;
  e.Vertex = vs;
  e.Fragment = fs;
  e.Program = program;
  this->Entries.push_front(std::move(e));
  ++this->Compiles;
  return program;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkShaderProgram> vtkPreIntegrationShaderPrograms::Compile(
  vtkOpenGLRenderWindow* win, const std::string& vs, const std::string& fs)
{
  std::string vertex = vs, fragment = fs;
  vtkNew<vtkPreIntegrationShaderDeclarations> declarations;
  const unsigned int outputs = declarations->Declare(vertex, fragment);
  auto program = vtkSmartPointer<vtkShaderProgram>::New();
  program->GetVertexShader()->SetSource(vertex);
  program->GetFragmentShader()->SetSource(fragment);
  program->SetNumberOfOutputs(outputs);
  if (!win->GetShaderCache()->ReadyShaderProgram(program)) // compiles, links, binds
  {
    program->ReleaseGraphicsResources(win);
    return nullptr;
  }
  return program;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationShaderPrograms::SetCapacity(int capacity)
{
  this->Capacity = std::max(capacity, 1); // (the programs beyond it go at the next Ready)
}

//------------------------------------------------------------------------------
void vtkPreIntegrationShaderPrograms::Trim(vtkWindow* win, size_t count)
{
  if (this->Entries.size() <= count)
  {
    return;
  }
  // vtkShaderProgram::ReleaseGraphicsResources unbinds whatever program is bound
  // (glUseProgram(0)): unbound through the cache first, so that it binds the next one
  // again rather than take it as still bound.
  vtkOpenGLRenderWindow* glWin = vtkOpenGLRenderWindow::SafeDownCast(win);
  if (glWin && glWin->GetShaderCache())
  {
    glWin->GetShaderCache()->ReleaseCurrentShader();
  }
  while (this->Entries.size() > count)
  {
    this->Entries.back().Program->ReleaseGraphicsResources(win);
    this->Entries.pop_back();
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegrationShaderPrograms::Release(vtkWindow* win)
{
  this->Trim(win, 0);
}

//------------------------------------------------------------------------------
void vtkPreIntegrationShaderPrograms::Drop()
{
  // vtkShaderProgram's destructor makes no GL call: their names went with the context.
  this->Entries.clear();
}
