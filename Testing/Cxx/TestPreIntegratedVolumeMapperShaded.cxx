// Regression image of the shaded pre-integrated mode (interpolated pre-integrated
// lighting under the automatic headlight, sharp transfer function, one slice per voxel)
// with numeric checks.
#include "PreIntegrationMapperShadedScene.h"

int TestPreIntegratedVolumeMapperShaded(int argc, char* argv[])
{
  return RunShadedScene(argc, argv, vtkPreIntegratedVolumeMapper::PreIntegrated);
}
