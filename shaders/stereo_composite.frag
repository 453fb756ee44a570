#version 120
// Combines the two eye images into the rig's output layout.
uniform sampler2D camctl_left;
uniform sampler2D camctl_right;
uniform float camctl_layout;  // 0 anaglyph, 1 side by side, 2 top-bottom, 3 separate (left shown)
varying vec2 camctl_texCoord;

void main() {
  vec2 uv = camctl_texCoord;
  if (camctl_layout < 0.5) {
    // Red-cyan anaglyph: the left eye behind the red filter, the right behind cyan.
    vec4 left = texture2D(camctl_left, uv);
    vec4 right = texture2D(camctl_right, uv);
    gl_FragColor = vec4(left.r, right.g, right.b, 1.0);
  } else if (camctl_layout < 1.5) {
    gl_FragColor = uv.x < 0.5 ? texture2D(camctl_left, vec2(2.0 * uv.x, uv.y))
                              : texture2D(camctl_right, vec2(2.0 * uv.x - 1.0, uv.y));
  } else if (camctl_layout < 2.5) {
    // Left eye on top (OpenGL rows run bottom-up).
    gl_FragColor = uv.y >= 0.5 ? texture2D(camctl_left, vec2(uv.x, 2.0 * uv.y - 1.0))
                               : texture2D(camctl_right, vec2(uv.x, 2.0 * uv.y));
  } else {
    gl_FragColor = texture2D(camctl_left, uv);
  }
}
