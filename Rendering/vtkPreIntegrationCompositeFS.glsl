//VTK::System::Dec

// Composites vtkPreIntegratedVolumeMapper's float accumulation target (premultiplied
// RGBA, one texel per viewport pixel) over the framebuffer; blending is
// glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA).
// Knows nothing of slices or transfer functions.

in vec2 texCoord; // texel centres at the viewport's pixel centres
uniform sampler2D accumulation;

//VTK::Output::Dec

void main()
{
  gl_FragData[0] = texture(accumulation, texCoord);
}
