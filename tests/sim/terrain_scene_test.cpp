// The terrain in MuJoCo: the scene's height field against the planner's HeightMap (MuJoCo's
// own ray casting as the oracle), and a short walk on a board.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "legik/sim/mjcf.hpp"
#include "legik/sim/mujoco_robot.hpp"
#include "legik/sim/walk_simulation.hpp"
#include "legik/terrain/boards.hpp"

namespace legik::sim {
namespace {

const std::string kLittleDog = std::string(LEGIK_SOURCE_DIR) + "/robots/littledog/littledog.robot.json";

// Ground height at (x, y) by casting a ray straight down from z = 1 m at MuJoCo's static geoms.
double rayHeight(const mjModel* m, const mjData* d, double x, double y) {
  const mjtNum from[3] = {x, y, 1.0}, down[3] = {0.0, 0.0, -1.0};
  int geom = -1;
  // All geom groups, static geoms included, no body excluded (the robot is moved away).
  const mjtNum distance = mj_ray(m, d, from, down, nullptr, 1, -1, &geom);
  return 1.0 - distance;
}

// LittleDog's scene over `map`, its height field filled: what WalkSimulation builds.
std::unique_ptr<MujocoRobot> terrainScene(const Model& model, const RobotDescription& robot, const HeightMap& map) {
  SceneOptions scene;
  scene.terrain = &map;
  auto mj = std::make_unique<MujocoRobot>(model, robot, generateMjcf(model, robot, scene));
  mj->fillHeightField(map);
  return mj;
}

TEST(TerrainScene, MujocoHeightFieldIsThePlannersMapAtEveryGridPoint) {
  const RobotDescription robot = RobotDescription::load(kLittleDog);
  const Model model = robot.buildModel();
  for (const char* name : {"rocks", "gap", "mesa"}) {
    const HeightMap map = makeBoard(name, 5).map;
    const std::unique_ptr<MujocoRobot> mj = terrainScene(model, robot, map);
    mjModel* m = mj->mjModelPtr();
    mjData* d = mj->mjDataPtr();
    // Move the robot far away so that rays hit only the ground.
    d->qpos[0] = 50.0;
    mj_forward(m, d);
    // MuJoCo stores the normalized elevation as float (24-bit mantissa): a relative error of
    // 6e-8 of the elevation range (≤ 0.21 m here) is 1.3e-8 m; the ray's own arithmetic adds
    // rounding of order 1e-15. At grid points both surfaces pass through the same heights; a
    // row/column swap or a flipped axis would miss by centimetres.
    // Interior points only: a ray exactly on the field's outer boundary may pass beside it.
    for (int i = 3; i < map.rows() - 1; i += 7)
      for (int j = 5; j < map.cols() - 1; j += 11) {
        const double x = map.origin().x() + j * map.resolution(), y = map.origin().y() + i * map.resolution();
        ASSERT_NEAR(rayHeight(m, d, x, y), map.at(i, j), 1e-6) << name << " at (" << x << ", " << y << ")";
      }
  }
}

TEST(TerrainScene, FeetOnTheRocksKeepEveryContact) {
  // A sphere on a height field makes one contact per nearby triangle prism (up to 50), so four
  // feet on the rocks can pass MuJoCo 2.2's default buffer of 100 contacts, which then drops
  // contacts and warns (mjWARN_CONTACTFULL). The robot, unpowered, is dropped with its feet a
  // few centimetres into the rock field and falls onto it: every contact must fit.
  const RobotDescription robot = RobotDescription::load(kLittleDog);
  const Model model = robot.buildModel();
  const HeightMap map = makeBoard("rocks", 1).map;
  const std::unique_ptr<MujocoRobot> mj = terrainScene(model, robot, map);
  mjModel* m = mj->mjModelPtr();
  mjData* d = mj->mjDataPtr();
  mj_resetDataKeyframe(m, d, 0);
  d->qpos[0] = 0.4;    // the middle of the field (x in [0.2, 0.6] m)
  d->qpos[2] -= 0.02;  // feet 2 cm into the rocks: a hard landing, many triangles touched
  int most = 0;
  for (int step = 0; step < 500; ++step) {
    mj_step(m, d);
    most = std::max(most, d->ncon);
  }
  EXPECT_EQ(d->warning[mjWARN_CONTACTFULL].number, 0) << "contacts at most " << most << ", buffer " << m->nconmax;
  EXPECT_EQ(d->warning[mjWARN_CNSTRFULL].number, 0);
  EXPECT_GE(m->nconmax, most);
  EXPECT_GT(most, 4);  // the feet did land (more than one contact each somewhere)
}

TEST(TerrainScene, GroundFrictionIsEveryContactsFriction) {
  // A terrain file's friction is the ground's (the grid's and the floor's around it). MuJoCo
  // takes the larger of two geoms' frictions: a ground friction below the feet's would vanish
  // unless the feet carry it too. MuJoCo's own contacts are the oracle, on the rocks' height
  // field and on the plane beside it.
  const RobotDescription robot = RobotDescription::load(kLittleDog);
  const Model model = robot.buildModel();
  const HeightMap map = makeBoard("rocks", 2).map;
  for (const double mu : {0.05, 2.5}) {
    SceneOptions scene;
    scene.terrain = &map;
    scene.floor_friction = mu;
    MujocoRobot mj(model, robot, generateMjcf(model, robot, scene));
    mj.fillHeightField(map);
    mjModel* m = mj.mjModelPtr();
    mjData* d = mj.mjDataPtr();
    for (const double x : {0.4, -0.1}) {  // on the rocks; on the floor plane (x < 0.2 m: no grid)
      mj_resetDataKeyframe(m, d, 0);
      d->qpos[0] = x;
      d->qpos[2] += 0.05;  // dropped onto whatever is there
      int touched = 0;
      for (int step = 0; step < 300; ++step) {
        mj_step(m, d);
        for (int c = 0; c < d->ncon; ++c, ++touched)
          ASSERT_EQ(d->contact[c].friction[0], mu) << "x = " << x << ", contact " << c;
      }
      EXPECT_GT(touched, 0) << "x = " << x;  // the feet landed
    }
  }
}

TEST(TerrainScene, FlatBoardWalkOneCycleMethod3) {
  // The terrain planner on the flat board: step-over swings, early-touch-down handling, and the
  // posture following (zero here) in a 6 s walk; it must walk as the flat gait does.
  const RobotDescription robot = RobotDescription::load(kLittleDog);
  WalkSettings settings = WalkSettings::forRobot(robot);
  settings.gait.cycles = 1;
  settings.controller.method = BalanceMethod::Method3;
  settings.terrain = std::make_shared<const HeightMap>();
  WalkSimulation sim(robot, settings);
  const WalkMetrics m = sim.run();
  EXPECT_FALSE(m.fell);
  EXPECT_GT(m.distance, 0.9 * m.planned_distance);
  EXPECT_GT(m.min_stability_margin, 0.0);
  // Clearance over the floor at least the planned 1 cm less the swing tracking error (method
  // 3's LF z rms is ~3.5 mm on flat ground, its max ~8 mm).
  EXPECT_GT(m.min_swing_clearance, 0.0);
  EXPECT_GE(m.min_planned_swing_clearance, settings.terrain_clearance);
}

}  // namespace
}  // namespace legik::sim
