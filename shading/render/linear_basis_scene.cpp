#include "shading/render/linear_basis_scene.hpp"

#include <algorithm>

#include "spectral/errors.hpp"
#include "spectral/integration/linear_basis.hpp"

namespace specshade {

LinearBasisScene project_scene(const PreparedScene& full, int components) {
  if (components < 1) throw InvalidArgument("a linear basis needs at least 1 component");
  std::vector<const Spectrum*> products{&full.white_spectrum, &full.background_spectrum};
  for (const PreparedObject& o : full.objects) {
    products.push_back(&o.spectral.ambient_object);
    for (std::size_t e = 0; e < o.spectral.light.size(); ++e) {
      products.push_back(&o.spectral.object_light[e]);
      products.push_back(&o.spectral.light[e]);
    }
  }
  const Eigen::Index bands = full.grid.size();
  // What a filter lets through is a product too: each filter's T(λ) times every product.
  std::vector<const Spectrum*> filters;
  for (const PreparedObject& o : full.objects)
    if (o.object->model.kind == ModelKind::Translucent && o.object->model.translucency.filter)
      filters.push_back(&o.transmission_spectral);
  const auto columns = static_cast<Eigen::Index>(products.size() * (1 + filters.size()));
  Eigen::MatrixXd A(bands, columns);
  Eigen::Index column = 0;
  for (const Spectrum* product : products) {
    A.col(column++) = product->matrix();
    for (const Spectrum* T : filters) A.col(column++) = (*product * *T).matrix();
  }
  const LeftSingularVectors svd = left_singular_vectors(A, false);
  const Eigen::VectorXd& sigma = svd.singular_values;
  Eigen::Index rank = 0;
  while (rank < sigma.size() && sigma(rank) > 1e-12 * sigma(0)) ++rank;
  const Eigen::Index m = std::min<Eigen::Index>(components, std::max<Eigen::Index>(rank, 1));

  LinearBasisScene b;
  b.full = &full;
  b.basis = svd.vectors.leftCols(m);
  b.to_CIE_RGB = full.grid.to_CIE_RGB() * b.basis;
  b.captured_energy = sigma.head(m).squaredNorm() / std::max(sigma.squaredNorm(), 1e-300);
  auto project = [&](const Spectrum& s) -> Spectrum { return (b.basis.transpose() * s.matrix()).array(); };
  b.white = project(full.white_spectrum);
  b.background = project(full.background_spectrum);
  for (const PreparedObject& o : full.objects) {
    ObjectTerms<Spectrum> t;
    t.ambient_object = project(o.spectral.ambient_object);
    for (std::size_t e = 0; e < o.spectral.light.size(); ++e) {
      t.object_light.push_back(project(o.spectral.object_light[e]));
      t.light.push_back(project(o.spectral.light[e]));
    }
    b.objects.push_back(std::move(t));
    b.transmission.push_back(b.basis.transpose() * o.transmission_spectral.matrix().asDiagonal() * b.basis);
  }
  return b;
}

}  // namespace specshade
