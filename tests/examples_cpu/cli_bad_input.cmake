# Runs cpu_render on bad input: exit status 2, empty stdout, one line on stderr.
foreach(args "--size;10x10" "--size;abc" "--models;nope" "--n;-1" "--n;2,x" "--light;0,0,0" "--light;1,2"
             "--exposure;0" "--scene;moon" "--threads;0" "--spp;1" "--bogus")
  execute_process(COMMAND "${PROGRAM}" ${args} --out "${WORK_DIR}/never.png"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REGEX MATCHALL "\n" lines "${err}")
  list(LENGTH lines nlines)
  if(NOT rc EQUAL 2 OR NOT out STREQUAL "" OR NOT nlines EQUAL 1)
    message(FATAL_ERROR "'${args}': status ${rc}, stdout '${out}', stderr '${err}'")
  endif()
endforeach()
if(EXISTS "${WORK_DIR}/never.png")
  message(FATAL_ERROR "bad input wrote an image")
endif()
