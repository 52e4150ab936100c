# The program's PNGs are byte for byte the same with 1 and 2 threads (spheres and furnace), and
# the non-terminal stderr is one final line (no progress bar unless --progress).
file(MAKE_DIRECTORY "${WORK_DIR}")
foreach(scene spheres furnace)
  foreach(threads 1 2)
    execute_process(COMMAND "${PROGRAM}" --scene ${scene} --size 200x240 --spp 16 --threads ${threads}
                            --out "${WORK_DIR}/${scene}_${threads}.png"
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    string(REGEX MATCHALL "\n" lines "${err}")
    list(LENGTH lines nlines)
    if(NOT rc EQUAL 0 OR NOT nlines EQUAL 1)
      message(FATAL_ERROR "${scene}, ${threads} threads: status ${rc}, stderr '${err}'")
    endif()
  endforeach()
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${WORK_DIR}/${scene}_1.png" "${WORK_DIR}/${scene}_2.png"
                  RESULT_VARIABLE same)
  if(NOT same EQUAL 0)
    message(FATAL_ERROR "${scene}: the PNGs of 1 and 2 threads differ")
  endif()
endforeach()
execute_process(COMMAND "${PROGRAM}" --size 200x240 --progress --out "${WORK_DIR}/progress.png"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err MATCHES "\\[#+\\] 100%")
  message(FATAL_ERROR "--progress: status ${rc}, stderr '${err}'")
endif()
