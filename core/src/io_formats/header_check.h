// Checks PCD and PLY headers against the file size before PCL sees the file. PCL sizes its buffer from the header
// alone (a PLY claiming 10^11 vertices makes it allocate for minutes), so a lying or truncated file must be refused
// here, with a message that says what the header claims and what the file holds.
#pragma once
#include <string>

namespace cc::formats {

// Throw cc::Error (Input) naming path when the header is malformed or promises more data than the file holds.
void checkPcdHeader(const std::string& path);
void checkPlyHeader(const std::string& path);

}  // namespace cc::formats
