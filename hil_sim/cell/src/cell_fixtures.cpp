//===- cell_fixtures.cpp - The fixtures: static boxes parts rest on -------===//
//
// A fixture is a static box whose top face centre is the layout's `position`.
// Its weight and force sensors read the vertical contact forces of the parts on
// it (cell_contacts.cpp); a fixture that is a resource of the task spec can lock
// (cell_assembly.cpp).
//
//===----------------------------------------------------------------------===//
#include "cell_model_impl.hpp"
#include "ode_math.hpp"

namespace rtgen_sil::internal {
namespace {

constexpr std::size_t kMaxFixtureContacts = 256;

}  // namespace

void CellModelImpl::build_fixtures() {
  const std::vector<FixtureLayout>& layouts = spec_.layout.fixtures;
  for (std::size_t f = 0; f < layouts.size(); ++f) {
    const FixtureLayout& fixture = layouts[f];
    const Eigen::Vector3d size(fixture.size[0], fixture.size[1], fixture.size[2]);
    const Eigen::Vector3d top(fixture.position[0], fixture.position[1], fixture.position[2]);
    dGeomID geom = make_box(space_, top - 0.5 * size.z() * Eigen::Vector3d::UnitZ(), size, 0.0);
    classify_geom(geom, GeomKind::kFixture, f, kCategoryStatic, kCategoryPart);
    fixtures_.push_back(geom);
  }
  fixture_force_.assign(fixtures_.size(), 0.0);
  fixture_locked_.assign(fixtures_.size(), -1);
  for (const ResourceEntry& entry : spec_.resources) {
    if (entry.kind == ResourceKind::kFixture && entry.index < fixture_locked_.size()) fixture_locked_[entry.index] = 0;
  }
  feedback_.resize(kMaxFixtureContacts);
  fixture_contacts_.reserve(kMaxFixtureContacts);
}

}  // namespace rtgen_sil::internal
