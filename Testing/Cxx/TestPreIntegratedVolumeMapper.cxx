// Regression image of the pre-integrated mode (sharp transfer function, one slice per
// voxel) with numeric checks against VTK's ray caster and post-classification.
#include "PreIntegrationMapperSharpScene.h"

int TestPreIntegratedVolumeMapper(int argc, char* argv[])
{
  return RunSharpScene(argc, argv, vtkPreIntegratedVolumeMapper::PreIntegrated);
}
