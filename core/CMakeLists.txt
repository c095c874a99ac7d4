# lithe's core libraries, layered: host (plugins) and activity (BDDL semantics) build on the
# SDK; world (the household world model) on activity; study (experiment specs) on all.
add_subdirectory(host)
add_subdirectory(activity)
add_subdirectory(world)
