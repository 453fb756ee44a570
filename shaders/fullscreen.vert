#version 120
// Full-screen passes (reduction, parameter update, composite): the quad's vertices are
// already in normalized device coordinates, so no matrix is applied.
varying vec2 camctl_texCoord;

void main() {
  camctl_texCoord = gl_Vertex.xy * 0.5 + 0.5;
  gl_Position = vec4(gl_Vertex.xy, 0.0, 1.0);
}
