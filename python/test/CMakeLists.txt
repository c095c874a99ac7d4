# The Python package's tests, run by Debian's python3 against the module of this build. Tests
# that need Gymnasium 0.29.1 or Stable-Baselines3 2.4.1 take their sources from
# LITHE_PYTHON_REFERENCE, a folder named when configuring (-D) or in the environment of ctest;
# without it they are skipped (exit 77) with a message saying so. Nothing outside the source tree
# is assumed.
set(LITHE_PYTHON_REFERENCE "" CACHE PATH
    "Gymnasium 0.29.1 and Stable-Baselines3 2.4.1 sources for the Python tests (optional)")
set(python_test_env
    "PYTHONPATH=${lithe_BINARY_DIR}/${LITHE_PYTHON_SUBDIR}"
    "LITHE_BIN=$<TARGET_FILE:lithe>"
    "PYTHONDONTWRITEBYTECODE=1"
    "OMP_NUM_THREADS=1"
    "TMPDIR=${lithe_BINARY_DIR}/test-tmp")
if(LITHE_PYTHON_REFERENCE)
  list(APPEND python_test_env "LITHE_REFERENCE_SRC=${LITHE_PYTHON_REFERENCE}")
endif()
file(MAKE_DIRECTORY "${lithe_BINARY_DIR}/test-tmp")
# name, test file, timeout (seconds)
set(python_tests
    env test_env.py 120
    vector test_vector.py 120
    encoder test_encoder.py 120
    study test_study.py 120
    determinism test_determinism.py 120
    check_env test_check_env.py 300
    sb3_ppo test_sb3_ppo.py 600)
list(LENGTH python_tests count)
math(EXPR last "${count} - 1")
foreach(i RANGE 0 ${last} 3)
  math(EXPR f "${i} + 1")
  math(EXPR t "${i} + 2")
  list(GET python_tests ${i} name)
  list(GET python_tests ${f} file)
  list(GET python_tests ${t} timeout)
  add_test(NAME python:${name} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python:${name} PROPERTIES ENVIRONMENT "${python_test_env}"
                       SKIP_RETURN_CODE 77 TIMEOUT ${timeout})
endforeach()
