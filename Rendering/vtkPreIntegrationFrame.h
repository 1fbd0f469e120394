/**
 * @file    vtkPreIntegrationFrame.h
 * @brief   What one render of vtkPreIntegratedVolumeMapper works from (private header):
 *          the validated input and the per-frame matrices, box and slicing set-up.
 *
 * Plain data, filled on the CPU by the mapper's frame set-up
 * (vtkPreIntegratedVolumeMapperFrame.cxx) and read by the draw, the slab passes and the
 * empty-space bounds. Knows no OpenGL and no transfer-function math.
 */
#ifndef vtkPreIntegrationFrame_h
#define vtkPreIntegrationFrame_h

#include "vtkMatrix4x4.h"
#include "vtkNew.h"

#include <vector>

class vtkDataArray;
class vtkImageData;
class vtkVolumeProperty;

// The validated input of a render.
struct vtkPreIntegrationInputInfo
{
  vtkImageData* Image = nullptr;
  vtkDataArray* Scalars = nullptr;
  bool Cells = false;
  int Extent[6] = { 0, 0, 0, 0, 0, 0 };
  int TextureSize[3] = { 0, 0, 0 };
  vtkVolumeProperty* Property = nullptr;
  int BlendMode = 0; // vtkPreIntegrationBlendModes::Mode
  // Independent components mixed in the slabs (vtkPreIntegrationComponents::Mixed): how
  // many are visible (1: one scalar), which, and their weights.
  int Components = 1;
  int ComponentIndices[4] = { 0, 1, 2, 3 };
  double ComponentWeights[4] = { 1.0, 1.0, 1.0, 1.0 };
  bool IsMixed() const { return this->Components > 1; }
  // Dependent components (vtkPreIntegrationComponents::Dependent): 2 (LA), 4 (RGBA), or 0.
  int Dependent = 0;
  // Whether the slabs read several channels (mixed or dependent components).
  bool IsMultiChannel() const { return this->IsMixed() || this->Dependent > 0; }
  // A mask input (vtkPreIntegrationMask), validated: binary, or a label map
  // (vtkPreIntegrationLabelMap) with LabelMap.
  vtkImageData* Mask = nullptr;
  bool LabelMap = false;
  // The label map's labels have gradient opacities (vtkPreIntegrationLabelMap).
  bool LabelGradientOpacity = false;
  // Smooth label boundaries (vtkPreIntegratedVolumeMapper::SmoothLabels), validated: of
  // the input's labels (SmoothLabels), or with a label map of the mask's (SmoothMask; the
  // input's scalars then as its interpolation says).
  bool SmoothLabels = false;
  bool SmoothMask = false;
};

// A vtkMatrix4x4 held by value: copying the frame copies the matrix (a brick's frame is
// the volume's frame, copied and changed; see vtkPreIntegrationVolumeBricks).
struct vtkPreIntegrationFrameMatrix
{
  vtkNew<vtkMatrix4x4> Matrix;
  vtkPreIntegrationFrameMatrix() = default;
  vtkPreIntegrationFrameMatrix(const vtkPreIntegrationFrameMatrix& o)
  {
    this->Matrix->DeepCopy(o.Matrix);
  }
  vtkPreIntegrationFrameMatrix& operator=(const vtkPreIntegrationFrameMatrix& o)
  {
    this->Matrix->DeepCopy(o.Matrix);
    return *this;
  }
  vtkMatrix4x4* operator->() const { return this->Matrix; }
  operator vtkMatrix4x4*() const { return this->Matrix; }
};

// Everything a frame's draw needs, computed on the CPU (copyable).
struct vtkPreIntegrationFrame
{
  bool Perspective = true;
  double Corners[8][3];  // the box's corners in eye coordinates
  double ZCut = 0.0;     // eye z just behind the near plane
  double ZFar = 0.0;     // eye z of the far plane
  double DepthA = 0.0;   // projection terms: window depth -> eye z
  double DepthB = 0.0;
  double Distance = 1.0; // slice spacing (eye = world units)
  double SampleDistance = 1.0; // between samples along a ray: Distance / SamplesPerSlab
  int SamplesPerSlab = 1;      // pre-integrated sub-slabs per slab (1: post-classification)
  int Level = 0;         // Distance = 2^Level times the full-quality spacing
  bool WorldLattice = false; // slices anchored on the world origin (else the nearest corner)
  double WorldOriginZ = 0.0; // eye z of the world origin
  float Projection[16];
  float EyeToTexture[16];
  float BoxLo[3];
  float BoxHi[3];
  std::vector<float> ClipPlanes; // 4 floats per plane, texture coordinates
  int Viewport[4] = { 0, 0, 0, 0 }; // x, y, w, h
  bool UseDepth = true;             // opaque geometry may be in the depth buffer
  double BoxLoIndex[3];             // the (cropped) box in index coordinates
  double BoxHiIndex[3];
  vtkPreIntegrationFrameMatrix IndexToEye;
  // Cropping by a region mask other than VTK_CROP_SUBVOLUME (0: none, or the sub-volume,
  // which crops the box instead): bit i keeps region i; the planes in texture coordinates.
  int CroppingMask = 0;
  float CropLo[3] = { 0.0f, 0.0f, 0.0f };
  float CropHi[3] = { 1.0f, 1.0f, 1.0f };
  // A brick of a volume in bricks (vtkPreIntegrationVolumeBricks) whose entry pass draws
  // the whole box's entry surface, kept where the entry point lies in [OwnLo, OwnHi)
  // (texture coordinates).
  bool Owned = false;
  float OwnLo[3] = { 0.0f, 0.0f, 0.0f };
  float OwnHi[3] = { 1.0f, 1.0f, 1.0f };
};

// Column-major float copy of a (row-major) vtkMatrix4x4, for glUniformMatrix4fv.
inline void vtkPreIntegrationToColumnMajor(const vtkMatrix4x4* m, float out[16])
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[c * 4 + r] = static_cast<float>(m->GetElement(r, c));
    }
  }
}

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationFrame.h
