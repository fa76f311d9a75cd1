// A LiDAR model as data: its scan pattern (a spinning elevation table, a rotating Risley-prism
// pair as in Livox sensors, or a table of beams read from a CSV) and its physics (lidar_physics.hpp).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "granary/core/units.hpp"
#include "granary/sim/lidar_physics.hpp"

namespace granary::sim {

enum class ScanPattern { kSpinning, kRisley, kTable };
enum class Density { kSparse, kDense };

struct SpinningPattern {
  std::vector<double> elevations_rad;  // one per laser, in firing order
  int columns = 1800;                  // firings per laser per revolution
  double period_s = 0.1;               // one revolution
};

// One rotating wedge prism. Its deviation at normal incidence is exact Snell refraction through
// the wedge, asin(n sin(wedge)) - wedge, unless `deviation_rad` is given directly (> 0).
struct RisleyPrism {
  double wedge_angle_rad = 0.0;
  double refractive_index = 1.5;
  double deviation_rad = 0.0;  // > 0 overrides wedge and index
  double rate_hz = 0.0;        // signed: opposite signs give a rosette
  double phase_rad = 0.0;

  double deviation() const;
};

// Two rotating prisms in front of one or more emitters. The deflections of the two prisms add as
// rotating vectors in the angle plane around the boresight (the first-order pair composition;
// each prism's deviation itself is exact). Emitters sit at fixed angular offsets from the
// boresight (the Avia's six lines, the Mid-360's four), all deflected by the same pair.
struct RisleyPattern {
  RisleyPrism prism1;
  RisleyPrism prism2;
  enum class Boresight { kX, kZ } boresight = Boresight::kX;                  // forward-looking, or upward (Mid-360)
  std::vector<Eigen::Vector2d> emitter_offsets_rad{Eigen::Vector2d::Zero()};  // (horizontal, vertical)
  double point_rate_hz = 100000.0;                                            // all emitters together
  double integration_time_s = 0.1;  // one frame; 0.1 .. 1 s for Livox front ends
};

// Beams read from a CSV of (time_s, azimuth_deg, zenith_deg), Livox's simulator layout.
struct TablePattern {
  std::vector<float> time_s;
  std::vector<Eigen::Vector3f> directions;  // unit, sensor frame
  std::vector<std::uint16_t> rings;
  double integration_time_s = 0.0;  // 0: the whole table; else beams with time < this
};

// The most beams one frame of one sensor may fire (docs/limits.md): about 1.5 GB of points and
// tens of seconds of ray casting on two cores.
constexpr double kMaxBeamsPerFrame = 1e7;

struct LidarModel {
  std::string name;
  ScanPattern pattern = ScanPattern::kSpinning;
  Density density = Density::kSparse;
  SpinningPattern spinning;
  RisleyPattern risley;
  TablePattern table;
  LidarPhysics physics;

  // Throws std::invalid_argument "NAME.FIELD: expected ..." when the model cannot be simulated.
  void validate() const;
  double frame_time_s() const;     // one revolution, one integration window, or the table's span
  double beams_per_frame() const;  // before the azimuth window and dropout: the work of one frame
};

// One beam of a scan, in the sensor frame, in scan order.
struct Beam {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit
  std::uint16_t ring = 0;  // laser index sorted by elevation (0 = lowest), as ROS drivers do
  float time_s = 0.0f;     // since the start of the scan
};

// Azimuth window (sensor frame, about z, from x towards y) outside which no beam is fired:
// models the part of the sweep blocked by the robot body on a given mount.
struct AzimuthWindow {
  double min_rad = -core::kPi;
  double max_rad = core::kPi;
  bool full() const { return max_rad - min_rad >= 2 * core::kPi - 1e-12; }
  bool contains(double azimuth_rad) const;
};

namespace detail {
class PatternBeams;
}

// Generates the beams of a scan by index, in scan order, cheaply enough to be called inside the
// ray-casting loop: per-column tables for spinning sensors, per-block prism rotations for Risley.
// Each pattern has its own generator (sim/src/beam_generator_*.cpp); this is what they share. The
// model must outlive the generator.
class BeamGenerator {
 public:
  // `vectorised`: the spinning columns and the Risley deflections and directions on AVX-512
  // where the CPU has it (the same floats as without; false is for the test that shows it).
  explicit BeamGenerator(const LidarModel& model, const AzimuthWindow& window = {}, bool vectorised = true);
  ~BeamGenerator();
  BeamGenerator(BeamGenerator&&) noexcept;
  BeamGenerator& operator=(BeamGenerator&&) noexcept;
  // Beams are generated in blocks of kBlock from multiples of kBlock (the simulator's unit of
  // parallel work is four of them), so that a beam never depends on the thread count.
  static constexpr std::size_t kBlock = 512;
  std::size_t size() const { return size_; }
  // Beams [first, first + count) into SoA arrays; the casting loop asks for one block at a time.
  void generate(std::size_t first, int count, float* dx, float* dy, float* dz, float* time_s,
                std::uint16_t* ring) const;

 private:
  std::unique_ptr<const detail::PatternBeams> pattern_;
  std::size_t size_ = 0;
};

// All beams of a scan (the generator's output as a vector), for tests and tools.
std::vector<Beam> scan_beams(const LidarModel& model, const AzimuthWindow& window = {});

std::string to_string(Density density);

}  // namespace granary::sim
