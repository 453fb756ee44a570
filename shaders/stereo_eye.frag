#version 120
// GPU-resident stereo eyes shade with the vertex color, times texture unit 0 when the
// rig reports the subgraph as textured (camctl_textured).
uniform sampler2D camctl_texture0;
uniform float camctl_textured;

void main() {
  vec4 color = gl_Color;
  if (camctl_textured > 0.5) color *= texture2D(camctl_texture0, gl_TexCoord[0].st);
  gl_FragColor = color;
}
