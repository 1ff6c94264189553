// Merging a wheel's contact points that share a face.

#include "contact_merge.hpp"

#include <cstddef>

namespace mobmanip::sim::physics {

int merge_wheel_contacts(ContactPoint* points, int* merge_count, int n) {
  int out = 0;
  for (int i = 0; i < n; ++i) {
    const ContactPoint c = points[i];
    int into = -1;
    for (int k = 0; k < out && into < 0; ++k)
      if (points[k].normal.dot(c.normal) > kMergeNormalCosine) into = k;
    if (into < 0) {
      points[out] = c;
      merge_count[out] = 1;
      ++out;
      continue;
    }
    ContactPoint& m = points[into];
    const double w = 1.0 / ++merge_count[into];  // running mean of the members' positions
    for (int a = 0; a < 3; ++a) m.pos[a] += w * (c.pos[a] - m.pos[a]);
    if (c.depth > m.depth) {
      m.depth = c.depth;
      m.normal = c.normal;
    }
  }
  return out;
}

}  // namespace mobmanip::sim::physics
