// A PLY header as granary reads it before PCL or OpenMesh do (ply_header_check.cpp), and the walk
// of the data it declares (ply_body_check.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace granary::core {

struct PlyProperty {
  std::string name;
  std::string type;        // the value type; for a list, the item type
  std::string count_type;  // a list's length type; empty for a scalar
  bool list = false;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  std::string format;  // ascii, binary_little_endian or binary_big_endian
  std::vector<PlyElement> elements;
  std::uint64_t data_offset = 0;
  int data_line = 0;  // the line number of the first data line (ASCII)
};

// Bytes of one value of a PLY scalar type; 0 for a name PLY does not define.
int ply_type_bytes(const std::string& type);

// Walks every element the header declares through the data: ASCII values that are numbers (whole
// numbers for integer types), binary data long enough, list lengths within 1000, and face
// vertex indices that name a vertex. Throws ConfigError naming the element, and for ASCII the line.
void check_ply_body(const std::string& path, const PlyHeader& header);

}  // namespace granary::core
