// The process exit statuses of every jamsim command (README's list).
#pragma once

namespace jamsim {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;

}  // namespace jamsim
