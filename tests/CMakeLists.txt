# The test suite: unit tests of the core, fixture plugins, CLI smoke tests.
add_subdirectory(activity)
