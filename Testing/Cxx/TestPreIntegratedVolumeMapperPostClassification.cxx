// Regression image of the post-classification mode (sharp transfer function, one slice
// per voxel: the rings pre-integration removes) with numeric checks.
#include "PreIntegrationMapperSharpScene.h"

int TestPreIntegratedVolumeMapperPostClassification(int argc, char* argv[])
{
  return RunSharpScene(argc, argv, vtkPreIntegratedVolumeMapper::PostClassification);
}
