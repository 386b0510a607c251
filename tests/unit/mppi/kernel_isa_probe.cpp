// Runs every MPPI kernel on one fixed scene and prints a hash of all the bytes they produce.
// tests/CMakeLists.txt builds this once per x86-64 ISA level (4, 4, 8 and 16 float lanes);
// kernel_isa_test.sh checks that every build the CPU can run prints the same hash, i.e. that what
// MPPI computes does not depend on the vector width the compiler picked.
#include <cstdint>
#include <cstdio>
#include <vector>

#include "mppi/kernels.hpp"

namespace k = gpmppi::mppi::kernels;

namespace {

std::uint64_t hash = 1469598103934665603ull;  // FNV-1a, 64 bit

template <class T>
void mix(const std::vector<T>& v) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(v.data());
  for (std::size_t i = 0; i < v.size() * sizeof(T); ++i) {
    hash ^= bytes[i];
    hash *= 1099511628211ull;
  }
}

}  // namespace

int main() {
  // 1000 rollouts (not a multiple of the lane count: the padding is exercised) of 90 steps.
  const int samples = 1000, padded = (samples + k::kLanes - 1) / k::kLanes * k::kLanes;
  const int horizon = 90;
  const std::size_t grid_size = static_cast<std::size_t>(horizon) * padded;

  // A 6 x 6 m grid at 0.05 m with a wall and a post ahead of the robot.
  const int width = 120, height = 120;
  std::vector<float> cells(static_cast<std::size_t>(width) * height, 0.f);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const bool wall = i >= 80 && i < 84 && j > 20;
      const bool post = (i - 50) * (i - 50) + (j - 90) * (j - 90) < 36;
      cells[static_cast<std::size_t>(j) * width + i] = wall ? 254.f : (post ? 100.f : 0.f);
    }
  }

  std::vector<float> u_v(horizon), u_w(horizon);
  for (int k = 0; k < horizon; ++k) {
    u_v[k] = 0.9f + 0.004f * static_cast<float>(k);
    u_w[k] = 0.3f - 0.007f * static_cast<float>(k);
  }

  std::vector<float> dv(grid_size), dw(grid_size), costs(padded), weights(padded);
  std::vector<float> sum_v(horizon), sum_w(horizon);
  for (int sampler = 0; sampler < 2; ++sampler) {
    for (int stops = 0; stops < 2; ++stops) {
      const std::uint64_t cycle = 7 + static_cast<std::uint64_t>(sampler);
      if (sampler == 0) {
        k::gaussian_noise(42, cycle, samples, padded, 0, horizon, 0, padded, 0.152f, 0.166f,
                          dv.data(), dw.data());
      } else {
        k::log_normal_noise(42, cycle, samples, padded, 0, horizon, 0, padded, 0.045f, 0.047f,
                            1.0233f, 0.2220f, dv.data(), dw.data());
      }
      k::RolloutInputs in;
      in.samples = samples;
      in.padded = padded;
      in.horizon = horizon;
      in.dt = 1.0f / 30;
      in.u_v = u_v.data();
      in.u_w = u_w.data();
      in.dv = dv.data();
      in.dw = dw.data();
      in.x0 = 1.0f;
      in.y0 = 3.0f;
      in.yaw0 = 0.2f;
      in.goal_x = 5.5f;
      in.goal_y = 1.0f;
      in.goal_yaw = -0.7f;
      in.q_x = 2.5f;
      in.q_y = 2.5f;
      in.q_yaw = 5.0f;
      in.crash_cost = 1000.f;
      in.footprint_half = 0.22f;
      in.grid = {cells.data(), width, height, 0.f, 0.f, 20.f};
      in.r_v = 0.572f / 0.152f;
      in.r_w = 0.572f / 0.166f;
      in.gamma_u = (1200.f - 1) / 2400.f;
      in.dt_scaled = sampler == 1;
      in.crash_stop_steps = stops == 1 ? 60 : 0;
      in.primitive_speeds = stops == 1 ? 3 : 0;
      in.primitive_turn_steps = 30;
      in.max_v = 1.5f;
      in.max_w = 2.0f;
      in.clamp_factor = sampler == 1 ? 0.6f : 1.0f;
      k::rollouts(in, 0, padded / k::kLanes, costs.data());
      // Weights of a fixed shape, so that weighted_sum is checked apart from libm's exp.
      for (int m = 0; m < padded; ++m) {
        weights[m] = m < samples ? 1.0f / (1.0f + static_cast<float>(m % 37)) : 0.0f;
      }
      k::weighted_sum(weights.data(), dv.data(), padded, 0, horizon, sum_v.data());
      k::weighted_sum(weights.data(), dw.data(), padded, 0, horizon, sum_w.data());
      mix(dv);
      mix(dw);
      mix(costs);
      mix(sum_v);
      mix(sum_w);
    }
  }

  std::vector<float> scalars;
  for (int i = -4000; i <= 4000; ++i) {
    const float x = 0.0123f * static_cast<float>(i);
    float s, c;
    k::sincos_poly(x, s, c);
    scalars.insert(scalars.end(), {s, c, k::exp_poly(x * 0.02f), k::log_poly(1e-3f + x * x)});
  }
  mix(scalars);

  std::printf("%016llx\n", static_cast<unsigned long long>(hash));
  return 0;
}
