# ctest driver of the consumer_* tests: prepares what a mode needs, then configures, builds and
# runs tests/consumer (or tests/consumer/strict) as a user's project would, in WORK_DIR.
#   -DMODE=find_package|pkg_config|subdirectory|fetchcontent|fetchcontent_system|vendored_glm|export|strict
#   -DSOURCE_DIR=<schlickbrdf> -DWORK_DIR=<scratch> -DGENERATOR=<cmake generator> -DCXX=<C++ compiler>
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(consumer "${SOURCE_DIR}/tests/consumer")
set(compiler "-DCMAKE_CXX_COMPILER=${CXX}")

function(run what)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(rc)
    message(FATAL_ERROR "consumer ${MODE}: ${what} failed (${rc}):\n${out}")
  endif()
  message(STATUS "consumer ${MODE}: ${what}: ok")
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

# schlickbrdf configured on its own (no tests, programs or bench) and installed straight away:
# no build step, as for a header-only package.
function(install_schlickbrdf prefix)
  run("configure schlickbrdf" "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/schlickbrdf-build"
      -G "${GENERATOR}" ${compiler} -DSCHLICKBRDF_BUILD_TESTS=OFF -DSCHLICKBRDF_BUILD_EXAMPLES=OFF
      -DSCHLICKBRDF_BUILD_BENCH=OFF)
  run("install without building" "${CMAKE_COMMAND}" --install "${WORK_DIR}/schlickbrdf-build" --prefix "${prefix}")
endfunction()

# A git repository holding what the library needs as a subproject (the top-level CMakeLists.txt,
# cmake/, include/, shaders/ and the files it installs), for FetchContent's GIT_REPOSITORY: so a
# FetchContent test also proves that the subproject needs nothing else of the tree.
function(make_git_repo out_url out_tag)
  set(repo "${WORK_DIR}/schlickbrdf.git-src")
  file(MAKE_DIRECTORY "${repo}")
  foreach(item CMakeLists.txt LICENSE README.md CHANGELOG.md cmake include shaders)
    file(COPY "${SOURCE_DIR}/${item}" DESTINATION "${repo}")
  endforeach()
  set(git git -c user.name=consumer -c user.email=consumer@localhost -c init.defaultBranch=main)
  execute_process(COMMAND ${git} init -q WORKING_DIRECTORY "${repo}" RESULT_VARIABLE rc)
  execute_process(COMMAND ${git} add -A WORKING_DIRECTORY "${repo}")
  execute_process(COMMAND ${git} commit -q -m "schlickbrdf for the consumer test" WORKING_DIRECTORY "${repo}"
                  RESULT_VARIABLE rc2)
  execute_process(COMMAND git rev-parse HEAD WORKING_DIRECTORY "${repo}" OUTPUT_VARIABLE tag
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(rc OR rc2 OR tag STREQUAL "")
    message(FATAL_ERROR "consumer ${MODE}: could not make the local git repository")
  endif()
  set(${out_url} "file://${repo}" PARENT_SCOPE)
  set(${out_tag} "${tag}" PARENT_SCOPE)
endfunction()

function(build_and_run_consumer)
  run("configure the consumer" "${CMAKE_COMMAND}" -S "${consumer}" -B "${WORK_DIR}/build" -G "${GENERATOR}"
      ${compiler} -DSCHLICKBRDF_CONSUMER_MODE=${MODE} ${ARGN})
  run("build" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
  run("run" "${WORK_DIR}/build/app")
  message(STATUS "${last_output}")
endfunction()

if(MODE STREQUAL "find_package")
  install_schlickbrdf("${WORK_DIR}/prefix")
  build_and_run_consumer("-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix")
elseif(MODE STREQUAL "pkg_config")
  install_schlickbrdf("${WORK_DIR}/prefix")
  find_program(PKG_CONFIG NAMES pkg-config REQUIRED)
  set(ENV{PKG_CONFIG_PATH} "${WORK_DIR}/prefix/share/pkgconfig")
  run("pkg-config shaderdir" "${PKG_CONFIG}" --variable=shaderdir schlickbrdf)
  string(STRIP "${last_output}" shaderdir)
  if(NOT EXISTS "${shaderdir}/schlickbrdf.glsl")
    message(FATAL_ERROR "consumer pkg_config: shaderdir '${shaderdir}' has no schlickbrdf.glsl")
  endif()
  run("pkg-config --modversion" "${PKG_CONFIG}" --modversion schlickbrdf)
  file(COPY "${consumer}/main.cpp" DESTINATION "${WORK_DIR}")
  run("compile and run with pkg-config's flags" sh "${consumer}/pkg_config_build.sh")
elseif(MODE STREQUAL "subdirectory" OR MODE STREQUAL "vendored_glm")
  if(MODE STREQUAL "vendored_glm")
    # The consumer's own copy of GLM, from the system headers.
    file(COPY /usr/include/glm DESTINATION "${WORK_DIR}/build/vendor")
  endif()
  build_and_run_consumer("-DSCHLICKBRDF_SOURCE_DIR=${SOURCE_DIR}")
elseif(MODE MATCHES "^fetchcontent")
  make_git_repo(url tag)
  build_and_run_consumer("-DSCHLICKBRDF_GIT_URL=${url}" "-DSCHLICKBRDF_GIT_TAG=${tag}")
elseif(MODE STREQUAL "export")
  make_git_repo(url tag)
  build_and_run_consumer("-DSCHLICKBRDF_GIT_URL=${url}" "-DSCHLICKBRDF_GIT_TAG=${tag}")
  run("install the consumer" "${CMAKE_COMMAND}" --install "${WORK_DIR}/build" --prefix "${WORK_DIR}/prefix")
  run("configure downstream" "${CMAKE_COMMAND}" -S "${consumer}/downstream" -B "${WORK_DIR}/downstream"
      -G "${GENERATOR}" ${compiler} "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix")
  run("build downstream" "${CMAKE_COMMAND}" --build "${WORK_DIR}/downstream")
  run("run downstream" "${WORK_DIR}/downstream/downstream")
elseif(MODE STREQUAL "strict")
  run("configure the strict consumer" "${CMAKE_COMMAND}" -S "${consumer}/strict" -B "${WORK_DIR}/build"
      -G "${GENERATOR}" ${compiler} "-DSCHLICKBRDF_SOURCE_DIR=${SOURCE_DIR}")
  run("build with the strict flags" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
  run("run" "${WORK_DIR}/build/instantiate_cxx17")
else()
  message(FATAL_ERROR "run_consumer.cmake: unknown MODE '${MODE}'")
endif()
