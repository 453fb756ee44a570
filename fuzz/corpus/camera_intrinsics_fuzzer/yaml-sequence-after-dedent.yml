%YAML:1.
 s:3
i-
-