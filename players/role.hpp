// The two players of the game.
#pragma once

namespace jamsim {

enum class Role : unsigned char { attacker = 0, defender = 1 };
inline const char* to_string(Role r) {
  return r == Role::attacker ? "attacker" : "defender";
}
inline Role opponent(Role r) {
  return r == Role::attacker ? Role::defender : Role::attacker;
}
inline int index(Role r) {
  return static_cast<int>(r);
}

}  // namespace jamsim
