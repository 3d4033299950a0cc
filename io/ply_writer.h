#ifndef THERMAL_SLAM_IO_PLY_WRITER_H_
#define THERMAL_SLAM_IO_PLY_WRITER_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace thermal_slam {
namespace io {

// The vertices of a point cloud as named per-point properties (columns), e.g.
// float x, y, z, temperature and uchar red, green, blue. Every column has one
// value per vertex.
class PlyVertices {
 public:
  enum class Type { kFloat, kUchar };
  struct Property {
    std::string name;
    Type type;
    std::vector<float> floats;    // kFloat
    std::vector<uint8_t> uchars;  // kUchar
    size_t size() const {
      return type == Type::kFloat ? floats.size() : uchars.size();
    }
  };

  // Adds a column; InvalidArgument if the name is taken, is not a plain word
  // or the column's length differs from the others'.
  absl::Status AddFloatProperty(const std::string& name,
                                std::vector<float> values);
  absl::Status AddUcharProperty(const std::string& name,
                                std::vector<uint8_t> values);

  size_t num_vertices() const;
  const std::vector<Property>& properties() const { return properties_; }
  // The column named 'name' of that type, or nullptr.
  const std::vector<float>* FloatProperty(const std::string& name) const;
  const std::vector<uint8_t>* UcharProperty(const std::string& name) const;

 private:
  absl::Status CheckNewColumn(const std::string& name, size_t size) const;
  std::vector<Property> properties_;
};

// The file's bytes: binary little-endian PLY 1.0 with one "vertex" element.
// 'comment' (may be empty) goes into the header, a "comment" line for each of
// its '\n'-separated lines.
std::string SerializePly(const PlyVertices& vertices,
                         const std::string& comment);

// Writes atomically (temporary file, then rename).
absl::Status WritePly(const std::string& path, const PlyVertices& vertices,
                      const std::string& comment);

// Reads a PLY written by WritePly or any binary little-endian PLY whose only
// element is "vertex" with float/float32 and uchar/uint8 properties. Errors
// name the file, the header line or the byte offset, and what was expected.
absl::StatusOr<PlyVertices> ReadPly(const std::string& path);
absl::StatusOr<PlyVertices> ParsePly(const std::string& bytes,
                                     const std::string& name_for_errors);

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_PLY_WRITER_H_
