# camctl-make-colorchecker-dataset: synthetic color-checker "video" for the kernel/ε
# optimisation of thesis ch. 5 §2.2 (see README.md).
add_executable(make-colorchecker-dataset main.cpp)
set_target_properties(make-colorchecker-dataset PROPERTIES
  OUTPUT_NAME camctl-make-colorchecker-dataset)
target_link_libraries(make-colorchecker-dataset PRIVATE camctl_sim camctl_common camctl_warnings)
install(TARGETS make-colorchecker-dataset RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
