#pragma once
// The bundle file checksum: "FNV-1a-64x4".
//
// The input is read as little-endian 64-bit words dealt round-robin to four lanes; each lane
// runs FNV-1a on whole words (lane = (lane ^ word) * FNV_prime), starting from the FNV-1a
// offset basis plus the lane number. Trailing bytes (size % 8) are folded into lane 0 with
// byte-wise FNV-1a. The four lanes and the byte count are then combined with FNV-1a on words
// and finalised with the SplitMix64 mixer. Four independent multiply chains run at several
// GB/s, so a 1 000 000-edge file is checked in well under its read time. Any change to one
// word is always detected (each lane step is a bijection of the lane state).

#include <cstddef>
#include <cstdint>

namespace bboe {

std::uint64_t bundleChecksum(const void* data, std::size_t size);

}  // namespace bboe
