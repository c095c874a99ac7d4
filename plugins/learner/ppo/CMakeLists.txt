# GCC 12 reports a false maybe-uninitialized inside its own AVX-512 intrinsics as Eigen uses
# them (the -march=x86-64-v4 variant).
set_source_files_properties(ppo_learner.cpp rollout.cpp update.cpp adam.cpp PROPERTIES COMPILE_OPTIONS
                            $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
lithe_add_plugin(learner ppo SOURCES ppo_learner.cpp config.cpp rollout.cpp update.cpp adam.cpp transfer.cpp
                 checkpoint.cpp LIBS Eigen3::Eigen ISA_VARIANTS)

if(LITHE_BUILD_TESTS)
  lithe_add_test(ppo_learner_test ppo_learner_test.cpp ppo_gradient_test.cpp ppo_checkpoint_test.cpp
                 LIBS lithe_learner_ppo_objects lithe_host_test_support lithe_sdk_testing
                 PLUGINS lithe_learner_ppo)
endif()

if(LITHE_BUILD_TESTS)
  lithe_add_test(ppo_end_to_end_test ppo_end_to_end_test.cpp LIBS lithe_study lithe_host)
  # the study loads the built plugins
  add_dependencies(ppo_end_to_end_test lithe_learner_ppo lithe_encoder_hashing
                   lithe_simulator_symbolic lithe_activity_bddl)
endif()

# The GEMM peak per ISA level (docs/benchmarks.md), built on demand.
foreach(level ${LITHE_ISA_LEVELS})
  add_executable(ppo_gemm_peak_${level} EXCLUDE_FROM_ALL gemm_peak.cpp)
  target_link_libraries(ppo_gemm_peak_${level} PRIVATE Eigen3::Eigen lithe_sdk)
  target_compile_options(ppo_gemm_peak_${level} PRIVATE -march=${level} -Wno-maybe-uninitialized)
  lithe_target_defaults(ppo_gemm_peak_${level})
endforeach()
