<?xml version="1.0"?>
<opencv_storage>
<image_width>1280</image_width>
<image_height>720</image_height>
<cameraMatrix type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>f</dt>
  <data>
    900. 0. 639.5 0. 900. 359.5 0. 0. 1.</data></cameraMatrix>
</opencv_storage>
