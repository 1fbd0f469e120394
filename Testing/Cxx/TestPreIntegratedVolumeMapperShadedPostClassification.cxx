// Regression image of the shaded post-classification mode (per-slice shading as VTK's
// ray caster shades per sample, automatic headlight, sharp transfer function, one slice
// per voxel) with numeric checks.
#include "PreIntegrationMapperShadedScene.h"

int TestPreIntegratedVolumeMapperShadedPostClassification(int argc, char* argv[])
{
  return RunShadedScene(argc, argv, vtkPreIntegratedVolumeMapper::PostClassification);
}
