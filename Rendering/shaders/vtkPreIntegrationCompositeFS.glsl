//VTK::System::Dec

// Composites vtkPreIntegratedVolumeMapper's float accumulation target (premultiplied
// RGBA, one texel per viewport pixel) over the framebuffer; blending is
// glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA), after the colour correction
// rgb * colorScale + colorBias * alpha (FinalColorWindow / Level; 1 and 0: none).
// Knows nothing of slices or transfer functions.

in vec2 texCoord; // texel centres at the viewport's pixel centres
uniform sampler2D accumulation;
uniform float colorScale;
uniform float colorBias;

//VTK::Output::Dec

void main()
{
  vec4 color = texture(accumulation, texCoord);
  color.rgb = color.rgb * colorScale + colorBias * color.a;
  gl_FragData[0] = color;
}
