// The distributor (tlm/distributor.h) in a SystemC harness of its own: a producer streams two
// slices, one consumer a PE takes its shares. Column x reaches PE x mod P, whole and in order;
// a slice takes ceil(nx ny / W) clocks; and a PE that does not take its share holds the whole
// stream back (one stream feeds every PE). SystemC elaborates once a process: one test.
#include "tlm/distributor.h"

// <tlm.h> first: the quantum keeper needs SystemC declared.
#include <gtest/gtest.h>
#include <tlm.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <memory>
#include <vector>

namespace erp::tlm_model {
namespace {

constexpr int kPes = 3, kNx = 8, kNy = 5, kSlices = 2, kW = 2;
// PE 2 takes nothing before this clock: the others must wait for it.
constexpr int kLateClock = 500;

std::uint16_t voxel(int slice, int x, int y) {
  return static_cast<std::uint16_t>(1000 * slice + 100 * y + x);
}

struct Taken {
  ColumnShare share;
  Stamp stamp;
};

SC_MODULE(Harness) {
  DesignPoint design;
  TimedFifo<SliceStream> in{"in", kSlices};
  std::vector<std::unique_ptr<TimedFifo<ColumnShare>>> out;
  std::vector<std::unique_ptr<TimedSignal>> free;
  std::unique_ptr<Distributor> distributor;
  std::vector<std::vector<Taken>> taken = std::vector<std::vector<Taken>>(kPes);

  SC_CTOR(Harness) {
    design.pes = kPes;
    design.slice_path = kW;
    std::vector<TimedFifo<ColumnShare>*> outs;
    std::vector<TimedSignal*> frees;
    for (int p = 0; p < kPes; ++p) {
      out.push_back(std::make_unique<TimedFifo<ColumnShare>>("share", 1));
      free.push_back(std::make_unique<TimedSignal>());
      outs.push_back(out.back().get());
      frees.push_back(free.back().get());
    }
    distributor = std::make_unique<Distributor>("distributor", design, in, outs, frees);
    SC_THREAD(produce);
    SC_THREAD(consume0);
    SC_THREAD(consume1);
    SC_THREAD(consume2);
  }

  sc_core::sc_time clocks(long long n) const {
    return static_cast<double>(n) * sc_core::sc_time(design.period_ns(), sc_core::SC_NS);
  }

  void produce() {
    tlm_utils::tlm_quantumkeeper qk;
    qk.reset();
    for (int p = 0; p < kPes; ++p) {
      for (int s = 0; s < kSlices; ++s) free[static_cast<std::size_t>(p)]->publish(s, clocks(0));
    }
    for (int s = 0; s < kSlices; ++s) {
      SliceStream slice;
      slice.seq = s, slice.index = s, slice.z = s, slice.nx = kNx, slice.ny = kNy;
      for (int y = 0; y < kNy; ++y) {
        for (int x = 0; x < kNx; ++x) slice.voxels.push_back(voxel(s, x, y));
      }
      in.put(std::move(slice), {clocks(0), clocks(0)}, qk);
    }
  }

  void consume0() { consume(0); }
  void consume1() { consume(1); }
  void consume2() { consume(2); }
  void consume(int p) {
    tlm_utils::tlm_quantumkeeper qk;
    qk.reset();
    if (p == 2) advance_to(qk, clocks(kLateClock));
    for (int s = 0; s < kSlices; ++s) {
      Taken t;
      t.share = out[static_cast<std::size_t>(p)]->get(t.stamp, qk);
      taken[static_cast<std::size_t>(p)].push_back(std::move(t));
    }
    qk.sync();
  }
};

TEST(Distributor, RoutesColumnXToPeXModPAndOnePeHoldsTheStreamBack) {
  tlm_utils::tlm_quantumkeeper::set_global_quantum(sc_core::sc_time(1, sc_core::SC_US));
  Harness h("harness");
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_MS));

  const long long slice_clocks = (kNx * kNy + kW - 1) / kW;
  for (int p = 0; p < kPes; ++p) {
    const auto& got = h.taken[static_cast<std::size_t>(p)];
    ASSERT_EQ(got.size(), static_cast<std::size_t>(kSlices)) << "PE " << p;
    for (int s = 0; s < kSlices; ++s) {
      const ColumnShare& share = got[static_cast<std::size_t>(s)].share;
      EXPECT_EQ(share.index, s);
      EXPECT_EQ(share.rows, kNy);
      EXPECT_EQ(share.columns, (kNx - p + kPes - 1) / kPes) << "PE " << p;
      ASSERT_EQ(share.voxels.size(), static_cast<std::size_t>(share.columns) * kNy);
      for (int lx = 0; lx < share.columns; ++lx) {
        for (int y = 0; y < kNy; ++y) {
          EXPECT_EQ(share.voxels[static_cast<std::size_t>(lx) * kNy + y],
                    voxel(s, lx * kPes + p, y))
              << "PE " << p << " slice " << s << " column " << lx << " row " << y;
        }
      }
      // The last beat is at least the slice's clocks after the first.
      const Stamp& st = got[static_cast<std::size_t>(s)].stamp;
      EXPECT_GE(st.last - st.first, h.clocks(slice_clocks));
    }
  }
  // Each PE's share FIFO holds one slice: the second slice cannot start before PE 2 has taken
  // its first, late; it streams to every PE at once.
  for (int p = 0; p < kPes; ++p) {
    EXPECT_GE(h.taken[static_cast<std::size_t>(p)][1].stamp.first, h.clocks(kLateClock))
        << "PE " << p;
  }
  EXPECT_LT(h.taken[0][0].stamp.first, h.clocks(kLateClock));
  EXPECT_EQ(h.distributor->counters().slices, kSlices);
  EXPECT_EQ(h.distributor->counters().voxels, static_cast<long long>(kSlices) * kNx * kNy);
}

}  // namespace
}  // namespace erp::tlm_model
