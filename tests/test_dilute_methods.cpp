// The dilute methods described once (ktc/dilute/dilute_methods.hpp): each option's default is its
// options struct's and its reference reaches its field; each column's getter reads the field it
// names on a real computation (Lucy 2D), and keys and names are unique.
#include <ktc/dilute/dilute_methods.hpp>
#include <ktc/potential/potential_spec.hpp>

#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <string>

using namespace ktc;

namespace {

/// Column c of r as a number (a status as its enum value).
template <class R>
double column_number(const MethodColumn<R>& c, const R& r) {
  return std::visit(
      [&](auto get) -> double {
        const auto v = get(r);
        if constexpr (std::is_same_v<decltype(v), const Status>) return static_cast<int>(v);
        else if constexpr (std::is_same_v<decltype(v), const char* const>) return -1;
        else return static_cast<double>(v);
      },
      c.get);
}

/// Every column of m on r equals `expected` (by name, the whole set: no column unchecked).
template <class O, class R>
void check_columns(const Method<O, R>& m, const R& r, const std::map<std::string, double>& expected) {
  CHECK(m.columns.size() == expected.size());
  for (const auto& c : m.columns) {
    INFO(m.name << " column " << c.name);
    REQUIRE(expected.count(c.name) == 1);
    CHECK(column_number(c, r) == expected.at(c.name));
  }
}

/// The option keys of m, in order, and unique.
template <class O, class R>
std::vector<std::string> keys(const Method<O, R>& m) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const auto& o : m.options) {
    CHECK(seen.insert(o.key).second);
    out.push_back(o.key);
  }
  return out;
}

double status(Status s) { return static_cast<int>(s); }

/// Lucy's 2D potential (a function: the potential registry is another file's static).
const Potential& lucy_2d() {
  static const Potential p = parse_potential("lucy", 2);
  return p;
}

}  // namespace

TEST_CASE("dilute methods: the options default to their structs' and reach their fields", "[method][dilute]") {
  CHECK(keys(deflection_method()) == std::vector<std::string>{"abs_tol"});
  CHECK(option_value(*deflection_method().option("abs_tol"), ScatteringOptions{}) == ScatteringOptions{}.abs_tol);
  CHECK(keys(cross_section_method()) == std::vector<std::string>{"rtol"});
  CHECK(option_value(*cross_section_method().option("rtol"), CrossSectionOptions{}) == CrossSectionOptions{}.rel_tol);
  const CollisionOptions c;
  CHECK(keys(omega_method()) == std::vector<std::string>{"rtol", "m", "k_B", "max_evaluations"});
  CHECK(option_value(*omega_method().option("rtol"), c) == c.rel_tol);
  CHECK(option_value(*omega_method().option("m"), c) == c.mass);
  CHECK(option_value(*omega_method().option("k_B"), c) == c.boltzmann);
  CHECK(option_value(*omega_method().option("max_evaluations"), c) == static_cast<double>(c.max_evaluations));
  const auto& t = transport_method();
  CHECK(keys(t) == std::vector<std::string>{"rtol", "tol", "m", "k_B", "max_evaluations"});
  const TransportOptions to;
  CHECK(option_value(*t.option("rtol"), to) == c.rel_tol);
  CHECK(option_value(*t.option("tol"), to) == SonineOrderOptions{}.order_tol);
  CHECK(option_value(*t.option("m"), to) == c.mass);
  CHECK(option_value(*t.option("k_B"), to) == c.boltzmann);
  CHECK(option_value(*t.option("max_evaluations"), to) == static_cast<double>(c.max_evaluations));
  const VirialOptions v;
  CHECK(keys(virial_method()) == std::vector<std::string>{"rtol", "k_B", "max_evaluations"});
  CHECK(option_value(*virial_method().option("rtol"), v) == v.rel_tol);
  CHECK(option_value(*virial_method().option("k_B"), v) == v.boltzmann);
  CHECK(option_value(*virial_method().option("max_evaluations"), v) == static_cast<double>(v.max_evaluations));
  // Writing through transport's nested references changes exactly their fields.
  TransportOptions o;
  std::get<std::function<double&(TransportOptions&)>>(t.option("tol")->ref)(o) = 1e-3;
  std::get<std::function<double&(TransportOptions&)>>(t.option("rtol")->ref)(o) = 1e-7;
  std::get<std::function<long&(TransportOptions&)>>(t.option("max_evaluations")->ref)(o) = 5;
  CHECK(o.sonine.order_tol == 1e-3);
  CHECK(o.collision.rel_tol == 1e-7);
  CHECK(o.collision.max_evaluations == 5);
  CHECK(o.collision.mass == c.mass);
  CHECK(o.sonine.order == SonineOrderOptions{}.order);
}

TEST_CASE("dilute methods: deflection's and cross_section's columns read their results", "[method][dilute]") {
  const Potential& lucy = lucy_2d();
  const DeflectionResult d = deflection(lucy, 1.0, 0.5);
  check_columns(deflection_method(), d,
                {{"r0", d.r0}, {"chi", d.chi}, {"chi_error", d.error}, {"status", status(d.status)},
                 {"evaluations", static_cast<double>(d.evaluations)}});
  CrossSectionOptions qo;
  qo.rel_tol = 1e-8;
  const CrossSectionValueResult q = cross_section(lucy, 1.0, 2, qo);
  const CrossSectionResult all = cross_sections(lucy, 1.0, 2, qo);
  CHECK(q.Q == all.Q[2]);
  CHECK(q.error == all.error[2]);
  check_columns(cross_section_method(), q, {{"Q", q.Q}, {"Q_error", q.error}, {"status", status(q.status)}});
}

TEST_CASE("dilute methods: omega's columns read collision_integral, collision_integrals' (l, s)",
          "[method][dilute]") {
  const Potential& lucy = lucy_2d();
  CollisionOptions o;
  o.rel_tol = 1e-8;
  const OmegaResult r = collision_integral(lucy, 1.0, 2, 2, o);
  const CollisionIntegralResult all = collision_integrals(lucy, 1.0, 2, 2, o, {{2, 2}});
  CHECK(r.omega == all.omega(2, 2));
  CHECK(r.omega_error == all.omega_error(2, 2));
  CHECK(r.omega_star == all.omega(2, 2) / hard_sphere_omega(2, 2, 2, 1.0, reference_diameter(lucy)));
  check_columns(omega_method(), r,
                {{"omega", r.omega}, {"omega_error", r.omega_error}, {"omega_star", r.omega_star},
                 {"status", status(r.status)}});
}

TEST_CASE("dilute methods: transport's columns read SonineOrderResult", "[method][dilute]") {
  const Potential& lucy = lucy_2d();
  CollisionOptions o;
  o.rel_tol = 1e-7;
  SonineOrderOptions so;
  so.order = 2;
  const SonineOrderResult r = transport_at_order(lucy, {1.0}, so, o).at(0);
  CHECK(r.eta.order == 2);
  check_columns(transport_method(), r,
                {{"T", r.T},
                 {"eta", r.eta.value},
                 {"eta_error", r.eta.error},
                 {"kappa", r.kappa.value},
                 {"kappa_error", r.kappa.error},
                 {"nD", r.nD.value},
                 {"nD_error", r.nD.error},
                 {"status", status(r.status)},
                 {"evaluations", static_cast<double>(r.evaluations)},
                 {"eta_order", r.eta.order},
                 {"kappa_order", r.kappa.order},
                 {"nD_order", r.nD.order},
                 {"eta_status", status(r.eta.status)},
                 {"kappa_status", status(r.kappa.status)},
                 {"nD_status", status(r.nD.status)}});
}

TEST_CASE("dilute methods: virial's columns read virial_coefficients, which are B2's and B3's", "[method][dilute]") {
  const Potential& lucy = lucy_2d();
  VirialOptions o;
  o.rel_tol = 1e-8;
  const VirialResult r = virial_coefficients(lucy, 1.0, o);
  const VirialCoefficient b2 = second_virial(lucy, 1.0, o), b3 = third_virial(lucy, 1.0, o);
  CHECK(r.B2.value == b2.value);
  CHECK(r.B3.value == b3.value);
  CHECK(r.status == worst(b2.status, b3.status));
  check_columns(virial_method(), r,
                {{"B2", b2.value}, {"B2_error", b2.error}, {"B3", b3.value}, {"B3_error", b3.error}, {"dB2_dT", b2.dT},
                 {"dB3_dT", b3.dT}, {"status", status(r.status)}});
}
