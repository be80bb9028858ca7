#include "players/codec/json_codec.hpp"

namespace jamsim::codec {

Json set_json(const EdgeSet& s) {
  return Json(s.to_list());
}

Json state_json(const State& x) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    if (x.cols() == 1) {
      out.push_back(x(i, 0));
      continue;
    }
    Json row = Json::array();
    for (Eigen::Index c = 0; c < x.cols(); ++c) row.push_back(x(i, c));
    out.push_back(row);
  }
  return out;
}

Json action_json(Role who, Step k, const Action& a, AttackMode mode) {
  Json j;
  j["k"] = k;
  if (who == Role::attacker) {
    j["normal"] = set_json(a.normal);
    j["strong"] = set_json(a.strong);
    if (mode == AttackMode::node) {
      j["normal_nodes"] = set_json(a.normal_nodes);
      j["strong_nodes"] = set_json(a.strong_nodes);
    }
  } else {
    j["recover"] = set_json(a.recover);
  }
  return j;
}

Json schedule_json(const DecisionSchedule& s) {
  Json j = Json::object();
  switch (s.kind()) {
    case DecisionSchedule::Kind::periodic:
      j["period"] = s.period();
      j["offset"] = s.offset();
      break;
    case DecisionSchedule::Kind::explicit_steps:
      j["steps"] = s.steps();
      break;
    case DecisionSchedule::Kind::never:
      j["never"] = true;
      break;
  }
  return j;
}

}  // namespace jamsim::codec
