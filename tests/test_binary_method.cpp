// The binary Green–Kubo description (ktc/md/green_kubo_binary_method.hpp): binary_columns is its
// expansion, in the order the app and Python have always had, each value the result's field.
#include <ktc/md/green_kubo_binary_method.hpp>
#include <ktc/md/green_kubo_method.hpp>

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace ktc;

TEST_CASE("binary Green-Kubo's description: its templates expand to the named values, each the field", "[method][md]") {
  BinaryGreenKuboResult r;
  r.x1 = 0.25, r.x2 = 0.75, r.D12.value = 1.5, r.D12.error = 0.1, r.D12.t_cut = 3;
  r.D1.value = 2, r.D1.error = 0.2, r.D2.value = 4, r.D2.error = 0.4, r.eta.value = 5, r.kappa.value = 6;
  r.run.steps = 1234;
  const std::vector<NamedValue> v = binary_columns(r, "Ar", "Kr");
  const std::vector<std::string> expected{"x_Ar", "x_Kr", "D12", "D12_error", "t_cut_D12", "D_Ar", "D_Ar_error", "D_Kr",
                                          "D_Kr_error", "eta", "eta_error", "t_cut_eta", "kappa", "kappa_error",
                                          "t_cut_kappa", "energy_per_current", "T_measured", "PV_pot", "PV_pot_error",
                                          "energy_drift", "steps"};
  REQUIRE(v.size() == expected.size());
  for (std::size_t k = 0; k < v.size(); ++k) CHECK(v[k].name == expected[k]);
  CHECK(v[0].value == 0.25);
  CHECK(v[1].value == 0.75);
  CHECK(v[5].value == 2);
  CHECK(v[6].value == 0.2);
  CHECK(v[7].value == 4);
  CHECK(v[8].value == 0.4);
  CHECK(v[9].value == 5);
  CHECK(v.back().value == 1234);
  CHECK(v.back().count);
  // its options are Green-Kubo's (green_kubo_binary takes GreenKuboOptions)
  CHECK(green_kubo_binary_method().options.size() == green_kubo_method().description.options.size());
}
