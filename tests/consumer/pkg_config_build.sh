#!/bin/sh
# consumer_pkg_config: a build without CMake, in the folder holding main.cpp, with PKG_CONFIG_PATH
# naming the installed share/pkgconfig (run_consumer.cmake sets it).
set -e
# [readme:pkg_config]
c++ -std=c++17 $(pkg-config --cflags schlickbrdf) main.cpp -o app
# [/readme]
./app
