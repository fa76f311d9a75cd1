// The check an OFF mesh passes before OpenMesh's reader sees it. That reader takes the vertex and
// face counts on trust, reserving memory for them before reading any vertex (a few bytes that
// declare 10^9 vertices take gigabytes and minutes), and reads them from a failed stream when
// the magic line is followed by anything else.
#pragma once

#include <string>

namespace granary::scenes {

// Throws SceneFileError naming the file and the line for an OFF file whose first line is not
// [ST][C][N]OFF [BINARY], whose counts are not three whole numbers, declare more than
// core::kMaxCloudPoints vertices or faces, or need more bytes than the file holds.
void check_off_header(const std::string& path);

}  // namespace granary::scenes
