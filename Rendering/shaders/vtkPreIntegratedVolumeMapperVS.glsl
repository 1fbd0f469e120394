//VTK::System::Dec
//VTK::PreIntegration::Defines

// Vertex shader of vtkPreIntegratedVolumeMapper. Vertices are in eye coordinates: slice
// polygons (SLICE_PASS) or the entry surface (the camera-facing box faces and the near
// plane's cross section). For a slice at eye depth z the slab's back end is the next slice
// plane, z - sampleDistance, along the viewing ray: per vertex, so the fragment shader only
// interpolates it.
// Knows nothing of the classification, the box test or clipping (the fragment shader's).

in vec3 vertexEC;

uniform mat4 projection;    // eye -> clip
uniform mat4 eyeToTexture;  // eye -> 3D texture coordinates
uniform float sampleDistance;
#ifdef REUSE_BACK_SAMPLES
uniform float sliceTop; // slice planes are z = sliceTop - (m + 1/2) d
flat out float sliceIndex;
#endif

out vec3 tcFront;
#ifdef SLICE_PASS
out vec3 tcBack;
#endif
#if defined(PERSPECTIVE) || !defined(SLICE_PASS)
out vec3 posEye;
#endif

void main()
{
  vec4 p = vec4(vertexEC, 1.0);
  gl_Position = projection * p;
  tcFront = (eyeToTexture * p).xyz;
#ifdef SLICE_PASS
#ifdef PERSPECTIVE
  // The ray through the vertex meets the plane z - d at vertex * (z - d) / z.
  vec3 back = vertexEC * ((vertexEC.z - sampleDistance) / vertexEC.z);
#else
  vec3 back = vec3(vertexEC.xy, vertexEC.z - sampleDistance);
#endif
  tcBack = (eyeToTexture * vec4(back, 1.0)).xyz;
#endif
#if defined(PERSPECTIVE) || !defined(SLICE_PASS)
  posEye = vertexEC;
#endif
#ifdef REUSE_BACK_SAMPLES
  sliceIndex = floor((sliceTop - vertexEC.z) / sampleDistance); // m, rounded
#endif
}
