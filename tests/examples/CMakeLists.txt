# README.md's code blocks are examples/readme's sources word for word, and they run: the
# kit added to a headless viewer of the sample town flies its transition; the follow
# camera follows; the planner without OSG plans.
camctl_add_test(test_examples SOURCES ReadmeSnippetsTest.cpp
  LIBS camctl_readme_snippets camctl_test_support)
