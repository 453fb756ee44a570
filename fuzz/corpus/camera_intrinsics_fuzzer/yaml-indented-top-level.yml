%YAML:1.
 t:d
-0
-0