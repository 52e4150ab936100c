// A second translation unit for test_one_definition.cpp: the addresses of the library's
// namespace-scope tables as this file sees them.
#include <schlickbrdf/schlickbrdf.hpp>

const void* model_table_address_in_other_tu() { return &schlickbrdf::model_table[0]; }
const void* phong_info_address_in_other_tu() { return &schlickbrdf::info(schlickbrdf::model::phong); }
const void* specularity_max_address_in_other_tu() { return &schlickbrdf::specularity_max<double>; }
