#version 120
// Copies a small texture texel by texel (the GPU controller's state: new -> previous).
uniform sampler2D camctl_input;
uniform vec2 camctl_inputSize;

void main() {
  gl_FragColor = texture2D(camctl_input, gl_FragCoord.xy / camctl_inputSize);
}
