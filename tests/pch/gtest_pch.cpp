// The owner of the precompiled GoogleTest header every test executable reuses (dc_add_test in
// the top CMakeLists.txt): nothing of its own to compile.
