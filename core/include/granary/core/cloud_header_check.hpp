// The checks a user's cloud (or PLY mesh) file passes before PCL's or OpenMesh's readers see it.
// Those readers trust a header: PCL allocates what POINTS or `element vertex` declares, reads
// past a short file and leaves a field zero when its type is not the one asked for; OpenMesh
// loops for ever on a PLY header without end_header. So each header is read here first and held
// against the file's real size.
#pragma once

#include <cstdint>
#include <string>

namespace granary::core {

// Throws ConfigError naming the file, the header line and the field for a PCD whose header is
// malformed, whose x, y, z are not single floats or doubles, or whose data does not hold the
// declared points (binary: too few bytes; compressed: sizes that disagree; ASCII: a line
// with the wrong number of values, a value that is not a number, a line count other than
// POINTS). Returns the declared point count.
std::uint64_t check_pcd_header(const std::string& path);

// The same for a PLY cloud or mesh: a header that ends with end_header (within 1000 lines), a
// vertex element with scalar float or double x, y, z, at most kMaxCloudPoints of any element,
// and data holding every declared element: numbers where ASCII values belong, enough bytes,
// and face vertex indices that name a vertex. Returns the declared vertex count.
std::uint64_t check_ply_header(const std::string& path);

}  // namespace granary::core
