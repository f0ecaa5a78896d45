#include "core/analysis/group_means.h"

#include <algorithm>
#include <string>

#include "core/common/errors.h"

namespace ms {

std::vector<GroupMembers> groupsInOrder(const std::vector<std::string>& groups) {
  std::vector<GroupMembers> result;
  for (int i = 0; i < static_cast<int>(groups.size()); ++i) {
    if (groups[i].empty()) continue;
    auto it = result.begin();
    while (it != result.end() && it->group != groups[i]) ++it;  // few groups: a linear scan keeps the order
    if (it == result.end()) {
      result.push_back({groups[i], {}});
      it = result.end() - 1;
    }
    it->members.push_back(i);
  }
  return result;
}

std::vector<Vec3> meanOfMembers(const std::vector<std::vector<Vec3>>& shapes, const std::vector<int>& members) {
  if (members.empty()) throw InvalidInputError("A mean shape needs at least one member.");
  for (int i : members) {
    if (i < 0 || i >= static_cast<int>(shapes.size())) {
      throw InvalidInputError("Mean shape member " + std::to_string(i) + " does not exist (" +
                              std::to_string(shapes.size()) + " shapes).");
    }
    if (shapes[i].size() != shapes[members.front()].size()) {
      throw InvalidInputError("Mean shape: shape " + std::to_string(i) + " has a different number of points.");
    }
  }
  std::vector<Vec3> mean(shapes[members.front()].size(), Vec3::Zero());
  for (int i : members) {
    for (std::size_t k = 0; k < mean.size(); ++k) mean[k] += shapes[i][k];
  }
  const double inverse = 1.0 / static_cast<double>(members.size());
  for (Vec3& m : mean) m *= inverse;
  return mean;
}

std::vector<std::optional<Vec3>> meanLandmarksOfMembers(
    const std::vector<std::vector<std::optional<Vec3>>>& landmarks, const std::vector<int>& members) {
  std::size_t count = 0;
  for (int i : members) count = std::max(count, landmarks.at(i).size());
  std::vector<std::optional<Vec3>> mean(count);
  for (std::size_t l = 0; l < count; ++l) {
    Vec3 sum = Vec3::Zero();
    int present = 0;
    for (int i : members) {
      if (l < landmarks[i].size() && landmarks[i][l]) {
        sum += *landmarks[i][l];
        ++present;
      }
    }
    if (present > 0) mean[l] = sum / static_cast<double>(present);
  }
  return mean;
}

}  // namespace ms
