#ifndef THERMAL_SLAM_COMMON_STRING_DISTANCE_H_
#define THERMAL_SLAM_COMMON_STRING_DISTANCE_H_

#include <string>
#include <vector>

namespace thermal_slam {
namespace common {

// Levenshtein edit distance (insertions, deletions, substitutions each cost 1).
int EditDistance(const std::string& a, const std::string& b);

// The candidate nearest to 'word' by edit distance, if it is near enough to be
// a plausible typo (distance at most max(2, |word| / 3)); else "".
std::string NearestString(const std::string& word,
                          const std::vector<std::string>& candidates);

}  // namespace common
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_COMMON_STRING_DISTANCE_H_
