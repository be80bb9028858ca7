# The game, the planners and the strategies (no kernel), and apart from them the player
# processes. Bottom up: players (roles, energy, schedules, the game's spec, the Strategy
# interface) <- game (rules, ties) <- search (planners) <- strategies.
jamsim_library(jamsim_players_core players schedule.cpp action_check.cpp)
target_link_libraries(jamsim_players_core PUBLIC jamsim_agents jamsim_step)

jamsim_library(jamsim_players_game players/game game/jam_game.cpp)
target_link_libraries(jamsim_players_game PUBLIC jamsim_players_core)

jamsim_library(jamsim_players_search players/search search/rolling_horizon.cpp
               search/move_tables.cpp search/parallel_rounds.cpp search/search.cpp
               search/search_last_stage.cpp search/greedy_planner.cpp
               search/restricted_moves.cpp
               search/local_game.cpp)
target_link_libraries(jamsim_players_search PUBLIC jamsim_players_game Boost::boost
                      Threads::Threads)

# One JSON encoding of states, actions and schedules, for the protocol and the trace alike.
jamsim_library(jamsim_players_codec players/codec codec/json_codec.cpp)
target_link_libraries(jamsim_players_codec PUBLIC jamsim_players_core nlohmann_json::nlohmann_json)

jamsim_library(jamsim_players_strategies players/strategies strategies/scripted_strategy.cpp
               strategies/external_strategy.cpp)
target_link_libraries(jamsim_players_strategies PUBLIC jamsim_players_search jamsim_players_codec
                      nlohmann_json::nlohmann_json)

# What a custom strategy links: the model and the planners, without the kernel.
add_library(jamsim_players INTERFACE)
set_target_properties(jamsim_players PROPERTIES EXPORT_NAME players)
add_library(jamsim::players ALIAS jamsim_players)
target_link_libraries(jamsim_players INTERFACE jamsim_players_strategies)

# The plain baseline planner: the specification the real planner is checked against (tests) and
# timed against (bench). Not installed.
add_library(jamsim_baseline STATIC search/baseline_planner.cpp)
target_link_libraries(jamsim_baseline PUBLIC jamsim_players_search PRIVATE jamsim_warnings)

jamsim_library(jamsim_players_process players/process process/player_process.cpp)
target_link_libraries(jamsim_players_process PUBLIC jamsim_players_core jamsim_agents_process
                      spdlog::spdlog)
