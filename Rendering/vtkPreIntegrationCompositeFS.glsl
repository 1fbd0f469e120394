//VTK::System::Dec

// Composites vtkPreIntegratedVolumeMapper's float accumulation target (premultiplied
// RGBA, one texel per viewport pixel) over the framebuffer; blending is
// glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA).

in vec2 texCoord;
uniform sampler2D accumulation;
uniform vec2 viewportOrigin;

//VTK::Output::Dec

void main()
{
  gl_FragData[0] = texelFetch(accumulation, ivec2(gl_FragCoord.xy - viewportOrigin), 0);
}
