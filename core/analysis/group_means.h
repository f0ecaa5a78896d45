#pragma once
// Group means and the grand mean of aligned shapes, and the matching mean landmark positions.
// Groups are listed in the order in which the specimens first name them.
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

struct GroupMembers {
  std::string group;
  std::vector<int> members;  // specimen indices, ascending
};

// Distinct non-empty group names in order of first appearance, with their specimens. Specimens with
// an empty group belong to no group (they still enter the grand mean and the PCA).
std::vector<GroupMembers> groupsInOrder(const std::vector<std::string>& groups);

// x̄_k = (1/|members|) Σ_{i ∈ members} x_ik, summed in member order. Throws InvalidInputError when
// members is empty or names a missing shape.
std::vector<Vec3> meanOfMembers(const std::vector<std::vector<Vec3>>& shapes, const std::vector<int>& members);

// Per landmark: the mean over those members that have it; std::nullopt where none has it.
std::vector<std::optional<Vec3>> meanLandmarksOfMembers(
    const std::vector<std::vector<std::optional<Vec3>>>& landmarks, const std::vector<int>& members);

}  // namespace ms
