// The data of a mixture export: each species through the one-species path (its like potential
// and mass), and the unlike pairs' first-order binary diffusion from one multicomponent run.
#include "export_detail.hpp"

#include <ktc/mixture/mixture_spec.hpp>
#include <ktc/mixture/mixture_transport.hpp>
#include <ktc/core/suggest.hpp>

namespace ktc {

void require_mixture_form(const ExportFormatInfo& f) {
  if (f.write_mixture) return;
  std::vector<std::string> with;
  for (const ExportFormatInfo& g : export_formats())
    if (g.write_mixture) with.push_back(g.name);
  throw InvalidArgument("export", "format", f.name,
                        "has no mixture form: export each species on its own, one file per species (ktc-export " + f.name +
                            " --potential SPEC --m MASS; in Python ktc.export(\"" + f.name + "\", potential, T, m=MASS)), or use " +
                            word_list(with) + ", which carries the whole mixture");
}

MixtureTransportData compute_mixture_transport_data(const Mixture& mix, const std::vector<double>& T,
                                                    const SonineOrderOptions& order, const CollisionOptions& opt,
                                                    bool si) {
  MixtureTransportData d;
  for (int i = 0; i < mix.size(); ++i) d.spec += (i ? ", " : "") + species_text(mix.species(i));
  for (int i = 0; i < mix.size(); ++i)
    for (int j = i + 1; j < mix.size(); ++j) d.spec += ", " + pair_text(mix, i, j);
  for (int i = 0; i < mix.size(); ++i) {
    CollisionOptions own = opt;
    own.mass = mix.mass(i);
    d.names.push_back(mix.species(i).name);
    d.species.push_back(compute_transport_data(mix.species(i).potential, T, ExportNeeds::transport, order, own, si));
  }
  if (mix.size() < 2) return d;
  SonineOrderOptions first = order;
  first.order = 1;
  const std::vector<double> equimolar(static_cast<std::size_t>(mix.size()), 1.0 / mix.size());
  const std::vector<double> points = d.species.front().temperatures();  // with the midpoints, as the species'
  const auto values = mixture_transport(mix, points, {equimolar}, first, opt);  // order 1: 𝒟_ij free of x
  for (int i = 0; i < mix.size(); ++i)
    for (int j = i + 1; j < mix.size(); ++j) d.pairs.emplace_back(i, j);
  d.pair_nD.assign(d.pairs.size(), {});
  for (const MixtureCoefficientsResult& v : values) {
    Status carried = Status::ok;  // the pairs' 𝒟_ij are what the file carries of this run
    for (std::size_t p = 0; p < d.pairs.size(); ++p) {
      const auto [i, j] = d.pairs[p];
      d.pair_nD[p].push_back(v.binary_diffusion.at(static_cast<std::size_t>(i * mix.size() + j)));
      carried = worst(carried, d.pair_nD[p].back().status);
    }
    d.pair_status.push_back(carried);
  }
  return d;
}

}  // namespace ktc
