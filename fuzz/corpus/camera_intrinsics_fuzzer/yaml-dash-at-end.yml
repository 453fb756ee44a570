%YAML:1.
 L:0
%-
-