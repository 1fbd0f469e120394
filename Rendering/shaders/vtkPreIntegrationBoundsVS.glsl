//VTK::System::Dec

// Vertex shader of vtkPreIntegratedVolumeMapper's empty-space bounds: the boundary
// surface of the visible bricks, in index coordinates.
// Knows nothing of the volume's scalars or the transfer function.

in vec3 vertexIC;

uniform mat4 indexToEye;
uniform mat4 projection; // eye -> clip

out float zEye;

void main()
{
  vec4 p = indexToEye * vec4(vertexIC, 1.0);
  p /= p.w;
  gl_Position = projection * p;
  zEye = p.z;
}
