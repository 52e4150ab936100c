// Known values: the library's namespace-scope tables and constants are one object in the whole
// program (inline constexpr), not one copy per translation unit. Before issue 10 model_table was
// a plain constexpr at namespace scope: &info(phong) differed between two TUs at -O2.
#include <catch2/catch.hpp>

#include <schlickbrdf/schlickbrdf.hpp>

const void* model_table_address_in_other_tu();
const void* phong_info_address_in_other_tu();
const void* specularity_max_address_in_other_tu();

TEST_CASE("known values: model_table and the constants are one object in every translation unit", "[known_values]") {
  CHECK(model_table_address_in_other_tu() == static_cast<const void*>(&schlickbrdf::model_table[0]));
  CHECK(phong_info_address_in_other_tu() == static_cast<const void*>(&schlickbrdf::info(schlickbrdf::model::phong)));
  CHECK(specularity_max_address_in_other_tu() == static_cast<const void*>(&schlickbrdf::specularity_max<double>));
}
