#version 120
// GPU-resident stereo (thesis ch. 4 §5): each eye reads (b, c_cvg, sensor shift) from the
// controller's parameter texture, so the parameters never travel through the CPU. The
// camera moves by ±b/2 along the view's x axis (parallel sensors) and the image window
// shifts toward the other eye (ch. 4 eq. 9): off-axis frusta, never toe-in.
uniform sampler2D camctl_stereoParameters;  // texel 0: (b, c_cvg, h / w_i, initialized)
uniform float camctl_stereoParametersWidth; // texels in the parameter texture
uniform float camctl_eyeSign;               // -1 left eye, +1 right eye

void main() {
  vec4 stereo = texture2DLod(camctl_stereoParameters,
                             vec2(0.5 / camctl_stereoParametersWidth, 0.5), 0.0);
  float interaxial = stereo.w > 0.5 ? stereo.x : 0.0;
  float sensorShift = stereo.w > 0.5 ? stereo.z : 0.0;
  vec4 eye = gl_ModelViewMatrix * gl_Vertex;
  eye.x -= camctl_eyeSign * 0.5 * interaxial * eye.w;  // camera at x = ±b/2
  vec4 clip = gl_ProjectionMatrix * eye;
  clip.x += camctl_eyeSign * 2.0 * sensorShift * clip.w;  // frustum shift h / w_i
  gl_Position = clip;
  gl_FrontColor = gl_Color;
  gl_BackColor = gl_Color;
  gl_TexCoord[0] = gl_MultiTexCoord0;
}
