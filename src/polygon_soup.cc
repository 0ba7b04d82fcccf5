#include "willmore/polygon_soup.h"

#include <string>

namespace willmore {
namespace {

std::string Describe(const char* what, const std::vector<int>& lines,
                     long long index) {
  std::string text = std::string(what) + " " + std::to_string(index);
  if (index >= 0 && index < static_cast<long long>(lines.size()) &&
      lines[index] > 0) {
    text += " (line " + std::to_string(lines[index]) + ")";
  }
  return text;
}

}  // namespace

std::string DescribeVertex(const PolygonSoup& soup, long long index) {
  return Describe("vertex", soup.point_lines, index);
}

std::string DescribeFace(const PolygonSoup& soup, long long index) {
  return Describe("face", soup.polygon_lines, index);
}

}  // namespace willmore
