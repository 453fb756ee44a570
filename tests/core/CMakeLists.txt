# camctl_core's own files (core/include/camctl/*.h): the atomic output file every writer
# uses — temporaries, refusals, permissions, removal from signal handlers.
camctl_add_test(test_core SOURCES AtomicOutputTest.cpp LIBS camctl_core camctl_test_support)
