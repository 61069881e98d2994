#include "builder/inclusions.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "kinds/column_kind.hpp"

namespace gp {

namespace {

[[noreturn]] void inclusion_error(const Scene& s, std::size_t k, const std::string& key, const std::string& why) {
  throw SceneError(fmt::format("{}: key 'inclusion[{}].{}': {}", s.source_name, k + 1, key, why));
}

}  // namespace

std::vector<InclusionSites> inclusion_sites(const Scene& s, const ColumnModel& m) {
  const ColumnKind& kind = column_kind(s.column.dimension);
  std::vector<InclusionSites> out;
  std::vector<int> owner(m.grain_count(), -1);  // which inclusion holds each grain
  for (std::size_t k = 0; k < s.inclusions.size(); ++k) {
    const InclusionDef& e = s.inclusions[k];
    InclusionSites site;
    site.grains = kind.grains_within(m, int(e.depth), e.x.value_or(0.5 * m.box_width), e.y.value_or(0.5 * m.box_breadth),
                                     e.radius);
    site.depth_top = m.rows, site.depth_bottom = -1;
    for (int g : site.grains) {
      const int z = m.depth_of_row(g / m.layer_size());
      site.depth_top = std::min(site.depth_top, z), site.depth_bottom = std::max(site.depth_bottom, z);
      if (owner[g] >= 0)
        inclusion_error(s, k, "depth", fmt::format("overlaps inclusion[{}] (both take grain {} at depth {})", owner[g] + 1, g, z));
      owner[g] = int(k);
    }
    if (site.depth_top < kInclusionFreeSurfaceRows)
      inclusion_error(s, k, "depth",
                      fmt::format("radius {} reaches depth {}, into the top {} {}s, which stay pristine (they start the "
                                  "incident pulse); bury it deeper or make it smaller",
                                  e.radius, site.depth_top, kInclusionFreeSurfaceRows, kind.layer));
    if (site.depth_bottom > m.rows - 2)
      inclusion_error(s, k, "depth",
                      fmt::format("radius {} reaches the fixed bottom {} (depth {}); raise it or make it smaller", e.radius,
                                  kind.layer, m.rows - 1));
    out.push_back(std::move(site));
  }
  // Touching inclusions are one object to the pulse: refuse them as overlapping.
  for (std::size_t c = 0; c < m.contact_count(); ++c) {
    const int a = owner[m.ca[c]], b = owner[m.cb[c]];
    if (a >= 0 && b >= 0 && a != b)
      inclusion_error(s, std::size_t(std::max(a, b)), "depth",
                      fmt::format("touches inclusion[{}] (grains {} and {} are in contact); move them apart",
                                  std::min(a, b) + 1, m.ca[c], m.cb[c]));
  }
  return out;
}

void apply_inclusions(const Scene& s, const std::vector<InclusionSites>& sites, std::vector<double>& masses,
                      std::vector<int>& removed) {
  for (std::size_t k = 0; k < sites.size(); ++k)
    for (int g : sites[k].grains) {
      if (s.inclusions[k].is_void) removed.push_back(g);
      else masses[g] = s.inclusions[k].mass_ratio * s.physics.mass;
    }
  std::sort(removed.begin(), removed.end());
  removed.erase(std::unique(removed.begin(), removed.end()), removed.end());
}

}  // namespace gp
