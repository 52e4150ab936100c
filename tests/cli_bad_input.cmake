# Runs the real binary on bad input: exit status 2, empty stdout, one line on stderr.
foreach(args "coef;--model;nope;--n;1" "coef;--model;phong;--n;-1" "albedo;--model;phong;--n;1;--theta-deg;90" "bogus"
             "convert;--from;ggx;--param;2;--to;phong" "convert;--from;nope;--param;1;--to;ggx" "fidelity;--nope"
             "threshold;--model;phong;--n-min;3;--n-max;2")
  execute_process(COMMAND "${PROGRAM}" ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REGEX MATCHALL "\n" lines "${err}")
  list(LENGTH lines nlines)
  if(NOT rc EQUAL 2 OR NOT out STREQUAL "" OR NOT nlines EQUAL 1)
    message(FATAL_ERROR "'${args}': status ${rc}, stdout '${out}', stderr '${err}'")
  endif()
endforeach()
