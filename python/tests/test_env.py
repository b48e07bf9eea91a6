import numpy as np
import pytest

import nbv_explore


def frontier_goal(env, observation, rng):
    """A random frontier cell's centre, in metres: the random policy of the guide."""
    frontiers = observation["frontiers"]
    row, column = frontiers[rng.integers(len(frontiers))]
    info = env.map_info()
    return (
        info["origin"][0] + (column + 0.5) * info["resolution"],
        info["origin"][1] + (row + 0.5) * info["resolution"],
    )


def run(env, seed, steps):
    rng = np.random.default_rng(seed)
    observation, info = env.reset(seed=seed)
    rewards = []
    for _ in range(steps):
        observation, reward, terminated, truncated, info = env.step(frontier_goal(env, observation, rng))
        rewards.append(reward)
        if terminated or truncated:
            break
    return observation, rewards, terminated, truncated, info


def test_reset_and_step_follow_the_gymnasium_api(rooms_world):
    env = nbv_explore.ExplorationEnv(rooms_world, crop_size=32)
    observation, info = env.reset(seed=1)
    assert set(observation) == {"map", "crop", "pose", "frontiers"}
    assert observation["map"].shape == env.observation_space["map"].shape
    assert observation["crop"].shape == (32, 32) and observation["pose"].shape == (3,)
    assert observation["frontiers"].ndim == 2 and observation["frontiers"].shape[1] == 2
    assert env.observation_space.contains(observation)
    assert info["time_s"] == 0.0 and info["step"] == "reset"
    goal = env.action_space.sample()
    assert env.action_space.contains(goal)
    result = env.step(goal)
    assert len(result) == 5
    observation, reward, terminated, truncated, info = result
    assert isinstance(reward, float) and isinstance(terminated, bool) and isinstance(truncated, bool)
    assert info["step"] in ("reached", "failed", "time_up", "episode_ended")


def test_the_map_is_a_read_only_view_in_the_cell_state_code(rooms_world):
    env = nbv_explore.ExplorationEnv(rooms_world)
    observation, _ = env.reset(seed=1)
    view = observation["map"]
    assert view.dtype == np.uint8 and not view.flags.writeable and not view.flags.owndata
    assert set(np.unique(view)) <= {0, 1, 2}
    grid = env.occupancy_grid()
    assert np.array_equal(view == 0, grid == -1) and np.array_equal(view == 2, grid == 100)
    with pytest.raises(ValueError):
        view[0, 0] = 1


def test_a_view_kept_over_a_reset_still_reads_its_own_map(rooms_world):
    env = nbv_explore.ExplorationEnv(rooms_world)
    observation, _ = env.reset(seed=1)
    env.step((5.0, 1.7))
    kept = observation["map"]
    before = kept.copy()
    env.reset(seed=2)
    assert np.array_equal(kept, before)


def test_the_reward_is_the_area_newly_seen(rooms_world):
    env = nbv_explore.ExplorationEnv(rooms_world)
    _, info = env.reset(seed=3)
    _, rewards, _, _, last = run(env, 3, 5)
    assert sum(rewards) == pytest.approx(last["explored_m2"] - info["explored_m2"])
    assert all(reward >= 0.0 for reward in rewards)


def test_a_reward_of_ones_own(rooms_world):
    env = nbv_explore.ExplorationEnv(rooms_world, reward=lambda before, after: -(after["time_s"] - before["time_s"]))
    env.reset(seed=3)
    _, reward, _, _, info = env.step((5.0, 1.7))
    assert reward == pytest.approx(-info["time_s"])


def test_terminated_when_nothing_reachable_is_left(rooms_world):
    env = nbv_explore.ExplorationEnv(rooms_world)
    _, _, terminated, truncated, info = run(env, 4, 200)
    assert terminated and not truncated
    assert info["outcome"] == "exploration_complete" and info["coverage"] > 0.95


def test_truncated_at_the_time_limit(rooms_world):
    env = nbv_explore.ExplorationEnv(rooms_world, time_limit=10.0, max_step_time=4.0)
    env.reset(seed=1)
    ends = []
    for _ in range(10):
        _, _, terminated, truncated, info = env.step((5.5, 2.8))
        ends.append(info["step"])
        if terminated or truncated:
            break
    assert truncated and not terminated and info["time_s"] == pytest.approx(10.0)
    assert ends[0] == "time_up"
    with pytest.raises(RuntimeError, match="reset"):
        env.step((1.0, 1.0))


def test_the_same_seed_gives_the_same_episode(rooms_world):
    first = run(nbv_explore.ExplorationEnv(rooms_world), 5, 6)
    second = run(nbv_explore.ExplorationEnv(rooms_world), 5, 6)
    without_wall_time = lambda info: {key: value for key, value in info.items() if key != "computation_s"}
    assert first[1] == second[1] and without_wall_time(first[4]) == without_wall_time(second[4])
    assert np.array_equal(first[0]["map"], second[0]["map"])


def test_a_goal_in_a_wall_fails_the_step_not_the_episode(rooms_world):
    env = nbv_explore.ExplorationEnv(rooms_world)
    env.reset(seed=1)
    for _ in range(12):  # more than the episode's give-ups in a row, for a planner
        _, _, terminated, truncated, info = env.step((0.05, 0.05))
        assert info["step"] == "failed" and not terminated and not truncated
    assert info["failed_goals"] == 12


def test_bad_actions_and_calls_are_refused(rooms_world):
    env = nbv_explore.ExplorationEnv(rooms_world)
    with pytest.raises(RuntimeError, match="reset"):
        nbv_explore.ExplorationEnv(rooms_world).step((1.0, 1.0))
    env.reset(seed=1)
    for bad in [(1.0,), (np.nan, 1.0), "north"]:
        with pytest.raises(ValueError, match="action"):
            env.step(bad)
    with pytest.raises(ValueError, match="crop_size"):
        nbv_explore.ExplorationEnv(rooms_world, crop_size=0)
    with pytest.raises(ValueError, match="max_step_time"):
        nbv_explore.ExplorationEnv(rooms_world, max_step_time=0.0)
    with pytest.raises(ValueError, match="dijkstra"):
        nbv_explore.ExplorationEnv(rooms_world, planner="dijkstra")
    with pytest.raises(ValueError, match="world_from_array"):
        nbv_explore.ExplorationEnv(rooms_world.occupancy)


def test_a_planner_can_choose_the_goals(rooms_world):
    env = nbv_explore.ExplorationEnv(rooms_world, planner="nearest_frontier")
    env.reset(seed=2)
    for _ in range(100):
        _, _, terminated, truncated, info = env.step(None)
        if terminated or truncated:
            break
    assert terminated and info["outcome"] in ("exploration_complete", "planner_gave_up")
    assert info["coverage"] > 0.9 and info["decisions"] >= 2


def test_render_draws_the_map(rooms_world):
    env = nbv_explore.ExplorationEnv(rooms_world, render_mode="rgb_array")
    env.reset(seed=1)
    picture = env.render()
    assert picture.shape == env.observation_space["map"].shape + (3,) and picture.dtype == np.uint8


def test_the_vector_form_steps_each_world_and_resets_the_ended(rooms_world):
    envs = nbv_explore.VectorExplorationEnv(
        [lambda: nbv_explore.ExplorationEnv(rooms_world, time_limit=20.0, max_step_time=8.0) for _ in range(2)],
        threads=2,
    )
    observations, infos = envs.reset(seed=7)
    assert len(observations) == 2 and infos[0]["pose"] != infos[1]["pose"]
    saw_reset = False
    for step in range(40):
        goals = [(5.0, 1.7), (1.0, 2.5)] if step % 2 else [(1.0, 1.0), (5.0, 2.5)]
        observations, rewards, terminated, truncated, infos = envs.step(goals)
        assert rewards.shape == (2,) and terminated.dtype == bool
        for i, (done, cut, info) in enumerate(zip(terminated, truncated, infos)):
            if done or cut:
                saw_reset = True
                assert info["final_info"]["outcome"] in ("time_limit", "exploration_complete")
                assert info["time_s"] == 0.0 and info["outcome"] == "running"  # the new episode's
                assert np.allclose(info["pose"], observations[i]["pose"])
                assert info["final_observation"]["map"].shape == observations[0]["map"].shape
        if saw_reset:
            break
    assert saw_reset
    envs.close()
    single = nbv_explore.ExplorationEnv(rooms_world, time_limit=20.0, max_step_time=8.0)
    single.reset(seed=7)
    _, reward, _, _, _ = single.step((5.0, 1.7))
    envs = nbv_explore.VectorExplorationEnv(
        [nbv_explore.ExplorationEnv(rooms_world, time_limit=20.0, max_step_time=8.0)]
    )
    envs.reset(seed=7)
    assert envs.step([(5.0, 1.7)])[1][0] == pytest.approx(reward)


def test_the_frontier_space_is_bounded_by_the_map(rooms_world):
    env = nbv_explore.ExplorationEnv(rooms_world)
    rows, columns = env.observation_space["map"].shape
    cells = env.observation_space["frontiers"].feature_space
    assert list(cells.high) == [rows - 1, columns - 1] and list(cells.low) == [0, 0]


def test_reset_refuses_an_unknown_option(rooms_world):
    env = nbv_explore.ExplorationEnv(rooms_world)
    with pytest.raises(ValueError, match="strt"):
        env.reset(seed=1, options={"strt": (1.0, 1.0, 0.0)})
    _, info = env.reset(seed=1, options={"start": (1.5, 1.2, 0.0)})
    assert np.hypot(info["pose"][0] - 1.5, info["pose"][1] - 1.2) < 0.2


def test_the_spaces_sample_what_they_contain(rooms_world):
    env = nbv_explore.ExplorationEnv(rooms_world)
    env.observation_space.seed(3)
    sample = env.observation_space.sample()
    assert np.all(np.isfinite(sample["pose"])) and sample["map"].shape == env.observation_space["map"].shape
    assert env.observation_space.contains(sample)
    assert env.action_space.contains(env.action_space.sample())


def test_a_bad_action_in_the_vector_form_moves_no_environment(rooms_world):
    envs = nbv_explore.VectorExplorationEnv([nbv_explore.ExplorationEnv(rooms_world) for _ in range(2)], threads=2)
    envs.reset(seed=1)
    with pytest.raises(ValueError, match="action"):
        envs.step([(5.0, 1.7), (np.nan, 1.0)])
    assert [env._sim.status()["time_s"] for env in envs.envs] == [0.0, 0.0]
    envs.close()


def test_without_a_render_mode_render_gives_none_and_an_ended_episode_takes_no_step(rooms_world):
    env = nbv_explore.ExplorationEnv(rooms_world)
    env.reset(seed=4)
    assert env.render() is None
    _, _, terminated, _, _ = run(env, 4, 200)
    assert terminated
    with pytest.raises(RuntimeError, match="reset"):
        env.step((1.0, 1.0))
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=-1)
