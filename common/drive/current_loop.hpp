#pragma once
// One amplifier output driving one coil (thesis §3.3): the drive's internal PI current controller, run at 10 kHz,
// its output voltage saturating at 73 V, on a coil of R = 2.6 ohm and L = 17 mH (eq. 3.1-3.3). The coil is
// integrated exactly over each PI period (the voltage is held), so the model has no integration error of its own.
// A 10 A fuse blows (and stays blown) above its rating.
namespace mf::drive {

struct CurrentLoopParams {
  double kp_v_per_a = 65.96;         // §3.3 (16.49 internal units)
  double ki_v_per_a_s = 68584;       // §3.3 (1.7146 internal units)
  double voltage_limit_v = 73;       // §3.3.1: saturates at 73.0 V
  double resistance_ohm = 2.6;       // §3.3.2
  double inductance_h = 0.017;
  double period_s = 1e-4;            // 10 kHz
  double fuse_a = 10;                // §4.3.1
};

class CurrentLoop {
 public:
  void set_params(const CurrentLoopParams& p);
  // One PI period towards `target_a` with the output stage powered from a bus of `bus_voltage_v` (the output
  // cannot exceed it). `enabled` false: output off, the coil discharges through the bridge.
  void step(double target_a, bool enabled, double bus_voltage_v);
  double current_a() const { return current_; }
  double voltage_v() const { return voltage_; }
  bool fuse_blown() const { return fuse_blown_; }
  // Simulation faults.
  void set_open_circuit(bool open) { open_ = open; }
  void reset();

 private:
  CurrentLoopParams p_;
  double decay_ = 0;      // exp(-R T / L)
  double integral_ = 0;   // integral of the error, A*s
  double current_ = 0;
  double voltage_ = 0;
  bool open_ = false;
  bool fuse_blown_ = false;
};

}  // namespace mf::drive
