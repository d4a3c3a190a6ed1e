#include "stages/retreat.h"

namespace tetfront::stages {

int retreat_from_front(BuildState& s) {
  // A tet with a face on the front lies behind that face.
  std::vector<int> doomed;
  for (int t = 0; t < int(s.tets.size()); ++t) {
    if (!s.tet_alive[t]) continue;
    const Tet& v = s.tets[t];
    if (s.front.find(v[1], v[2], v[3]) >= 0 || s.front.find(v[0], v[2], v[3]) >= 0 ||
        s.front.find(v[0], v[1], v[3]) >= 0 || s.front.find(v[0], v[1], v[2]) >= 0)
      doomed.push_back(t);
  }
  for (int t : doomed) s.remove_tet(t);
  return int(doomed.size());
}

}  // namespace tetfront::stages
