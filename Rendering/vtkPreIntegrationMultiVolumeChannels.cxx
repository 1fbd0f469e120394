// vtkPreIntegrationMultiVolumeChannels: same-grid ports of a vtkMultiVolume packed four to a
// texture (one fetch reads them all). Knows the ports and the textures, not the shaders.
#include "vtkPreIntegrationMultiVolumeChannels.h"

#include "vtkDataArray.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPreIntegrationVolumeTexture.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cstring>

struct vtkPreIntegrationMultiVolumeChannels::Group
{
  vtkPreIntegrationVolumeTexture Texture;
  std::vector<vtkMTimeType> Times; // the arrays' when uploaded
  int Size[3] = { 0, 0, 0 };
  bool Used = false; // this frame
};

namespace
{
using Port = vtkPreIntegrationMultiVolume::Port;

// Whether ports a and b are on the same grid, as the shader reads them: the same texture
// size, data kind, type, index -> texture mapping, box and interpolation.
bool SameGrid(const Port& a, const Port& b)
{
  return std::equal(a.TextureSize, a.TextureSize + 3, b.TextureSize) && a.Cells == b.Cells &&
    a.Scalars->GetDataType() == b.Scalars->GetDataType() &&
    std::equal(a.ToTexture, a.ToTexture + 16, b.ToTexture) &&
    std::equal(a.BoxLo, a.BoxLo + 3, b.BoxLo) && std::equal(a.BoxHi, a.BoxHi + 3, b.BoxHi) &&
    a.Property->GetInterpolationType() == b.Property->GetInterpolationType();
}

// 8- and 16-bit integers, contiguous: exact in a 16-bit channel, copied as bytes.
bool Packable(vtkDataArray* a)
{
  const int t = a->GetDataType();
  return (t == VTK_UNSIGNED_CHAR || t == VTK_CHAR || t == VTK_SIGNED_CHAR ||
           t == VTK_UNSIGNED_SHORT || t == VTK_SHORT) &&
    a->HasStandardMemoryLayout();
}

// The arrays interleaved as the n components of one array of their type.
vtkSmartPointer<vtkDataArray> Interleave(const std::vector<vtkDataArray*>& arrays)
{
  const int n = static_cast<int>(arrays.size());
  vtkSmartPointer<vtkDataArray> out =
    vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(arrays[0]->GetDataType()));
  out->SetNumberOfComponents(n);
  const vtkIdType count = arrays[0]->GetNumberOfTuples();
  out->SetNumberOfTuples(count);
  const int size = arrays[0]->GetDataTypeSize();
  unsigned char* dst = static_cast<unsigned char*>(out->GetVoidPointer(0));
  for (int c = 0; c < n; ++c)
  {
    const unsigned char* src = static_cast<const unsigned char*>(arrays[c]->GetVoidPointer(0));
    for (vtkIdType i = 0; i < count; ++i)
    {
      std::memcpy(dst + (i * n + c) * size, src + i * size, size);
    }
  }
  return out;
}
}

//------------------------------------------------------------------------------
vtkPreIntegrationMultiVolumeChannels::vtkPreIntegrationMultiVolumeChannels() = default;

//------------------------------------------------------------------------------
vtkPreIntegrationMultiVolumeChannels::~vtkPreIntegrationMultiVolumeChannels() = default;

//------------------------------------------------------------------------------
bool vtkPreIntegrationMultiVolumeChannels::Update(vtkOpenGLRenderWindow* win,
  std::vector<Port>& ports, int& uploads, std::string& error)
{
  const int count = static_cast<int>(ports.size());
  this->PortGroups.assign(count, nullptr);
  for (auto& g : this->Groups)
  {
    g.second->Used = false;
  }
  // Groups of up to four same-grid ports, in port order, each led by its first port.
  std::vector<std::vector<int>> groups;
  for (int i = 0; i < count; ++i)
  {
    ports[i].Source = -1;
    ports[i].Channel = 0;
    if (!Packable(ports[i].Scalars) || ports[i].Brick >= 0)
    {
      continue; // (a port in bricks reads its bricks' textures)
    }
    auto it = std::find_if(groups.begin(), groups.end(), [&](const std::vector<int>& g) {
      return g.size() < 4 && SameGrid(ports[g[0]], ports[i]);
    });
    if (it == groups.end())
    {
      groups.push_back({ i });
    }
    else
    {
      it->push_back(i);
    }
  }
  for (const std::vector<int>& members : groups)
  {
    if (members.size() < 2)
    {
      continue; // (a lone port keeps its own texture)
    }
    std::vector<vtkDataArray*> arrays;
    std::vector<vtkMTimeType> times;
    for (const int i : members)
    {
      arrays.push_back(ports[i].Scalars);
      times.push_back(ports[i].Scalars->GetMTime());
    }
    std::unique_ptr<Group>& slot = this->Groups[arrays];
    if (!slot)
    {
      slot.reset(new Group);
    }
    Group& g = *slot;
    const Port& lead = ports[members[0]];
    vtkTextureObject* tex = g.Texture.GetTexture();
    if (!tex || !tex->GetHandle() || g.Times != times ||
      !std::equal(lead.TextureSize, lead.TextureSize + 3, g.Size))
    {
      g.Texture.ReleaseGraphicsResources(win);
      const int components[4] = { 0, 1, 2, 3 };
      if (!g.Texture.UploadComponents(win, Interleave(arrays), lead.TextureSize, components,
            static_cast<int>(arrays.size()), error))
      {
        error = "port " + std::to_string(lead.Index) + " and the ports on its grid: " + error;
        return false;
      }
      g.Times = times;
      std::copy(lead.TextureSize, lead.TextureSize + 3, g.Size);
      ++uploads;
    }
    g.Used = true;
    for (size_t c = 0; c < members.size(); ++c)
    {
      ports[members[c]].Source = members[0];
      ports[members[c]].Channel = static_cast<int>(c);
      this->PortGroups[members[c]] = &g;
    }
  }
  // The groups of arrays no longer packed together are freed.
  for (auto it = this->Groups.begin(); it != this->Groups.end();)
  {
    if (!it->second->Used)
    {
      it->second->Texture.ReleaseGraphicsResources(win);
      it = this->Groups.erase(it);
    }
    else
    {
      ++it;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
vtkPreIntegrationVolumeTexture* vtkPreIntegrationMultiVolumeChannels::GetTexture(int i) const
{
  return i >= 0 && i < static_cast<int>(this->PortGroups.size()) && this->PortGroups[i]
    ? &this->PortGroups[i]->Texture
    : nullptr;
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationMultiVolumeChannels::GetMemorySize() const
{
  vtkIdType bytes = 0;
  for (const auto& g : this->Groups)
  {
    bytes += g.second->Texture.GetMemorySize();
  }
  return bytes;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolumeChannels::Release(vtkWindow* win)
{
  for (auto& g : this->Groups)
  {
    g.second->Texture.ReleaseGraphicsResources(win);
  }
  this->Groups.clear();
  this->PortGroups.clear();
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolumeChannels::Drop()
{
  for (auto& g : this->Groups)
  {
    g.second->Texture.Drop();
  }
  this->Groups.clear();
  this->PortGroups.clear();
}
