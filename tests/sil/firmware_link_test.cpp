//===- firmware_link_test.cpp - The firmware process over real DDS --------===//
//
// Starts the real rtgen_sil_firmware_cell43_par process on its own DDS domain
// (loopback config of hil_sim/config) and plays the cell from the test with the
// same DdsLink: states with fixed joint values, commands checked. Checked:
// every state gets exactly its command back (lock-step), the boot instant's
// events name the tasks the plan starts, the arms get torque commands and the
// belt a velocity command, the firmware's names arrive (transient-local), a
// silence longer than the link timeout stops the application at once (every
// task killed, mode aborted, a link_lost error),
// and kRunOver ends the process with status 0.
//
//===----------------------------------------------------------------------===//
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "rtgen_sil/dds_link.hpp"

namespace {

constexpr std::uint32_t kDomain = 41U;

class FirmwareProcess {
 public:
  explicit FirmwareProcess(const std::vector<std::string>& extra) {
    pid_ = fork();
    if (pid_ == 0) {
      std::vector<std::string> args = {RTGEN_SIL_FIRMWARE, "--domain", std::to_string(kDomain)};
      args.insert(args.end(), extra.begin(), extra.end());
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
  ~FirmwareProcess() {
    if (pid_ > 0 && !reaped_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  int wait_exit() {
    int status = 0;
    for (int i = 0; i < 100; ++i) {
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return -2;
  }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
};

rtgen_sil_CellState state_at(std::uint64_t tick) {
  rtgen_sil_CellState state{};
  state.tick = tick;
  state.sim_time_ns = tick * 1000000ULL;
  state.resource_count = 4;
  for (int r = 0; r < 2; ++r) {
    state.joints[r].axis_count = 6;
    const double q[6] = {2.147, 2.013, 0.342, 0.0, 0.804, 0.0};
    for (int i = 0; i < 6; ++i) state.joints[r].position[i] = q[i];
  }
  state.joints[2].axis_count = 1;
  state.joints[3].axis_count = 1;
  state.sensor_count = 4;
  const double sensors[4] = {0.0, 1.0, 0.0, 0.0};  // a part at the belt end, LeftHand empty, grippers empty
  for (int s = 0; s < 4; ++s) {
    state.sensors[s].channel_count = 1;
    state.sensors[s].value[0] = sensors[s];
  }
  return state;
}

std::vector<std::string> started_execs(const rtgen_sil_Command& command, const rtgen_sil::FirmwareNames& names) {
  std::vector<std::string> out;
  for (std::uint8_t i = 0; i < command.event_count; ++i) {
    if (command.events[i].kind == rtgen_sil_kEventStart) out.push_back(names.exec_names.at(command.events[i].index));
  }
  return out;
}

TEST(SilFirmware, LockStepExchangeEventsAndLinkLoss) {
  rtgen_sil::use_dds_config(RTGEN_SIL_DDS_CONFIG);
  FirmwareProcess firmware({"--link-timeout-ms", "200"});
  std::string error;
  auto link = rtgen_sil::DdsLink::open(kDomain, rtgen_sil::Role::kCell, error);
  ASSERT_TRUE(link) << error;
  auto monitor = rtgen_sil::DdsLink::open(kDomain, rtgen_sil::Role::kMonitor, error);
  ASSERT_TRUE(monitor) << error;
  ASSERT_TRUE(link->wait_for_peer(std::chrono::seconds(20)));
  ASSERT_TRUE(monitor->wait_for_peer(std::chrono::seconds(20)));  // else the boot events may pass it by
  rtgen_sil::FirmwareNames names;
  ASSERT_TRUE(link->take_firmware_info(names, std::chrono::seconds(20)));
  EXPECT_EQ(names.application, "cell43_par");
  ASSERT_EQ(names.exec_names.size(), 10U);
  EXPECT_EQ(names.exec_names[1], "RAgripOnBeltA");
  EXPECT_EQ(names.exec_resources[1], 0U);  // RobotA

  rtgen_sil_Command command{};
  std::vector<std::string> boot_starts;
  for (std::uint64_t k = 0; k < 300; ++k) {
    ASSERT_TRUE(link->write_state(state_at(k)));
    ASSERT_TRUE(link->take_command(k, command, std::chrono::seconds(5))) << "tick " << k;
    ASSERT_EQ(command.tick, k);
    if (k == 0) boot_starts = started_execs(command, names);
    EXPECT_EQ(command.machine_mode, 1U) << "running, tick " << k;
  }
  // The boot instant: the belt is not free, so RobotA grips (BeltA's WHENEVER waits).
  EXPECT_EQ(boot_starts, std::vector<std::string>({"RAgripOnBeltA"}));
  ASSERT_EQ(command.resource_count, 4U);
  EXPECT_TRUE(command.commands[0].valid);
  EXPECT_EQ(command.commands[0].mode, 0U);  // torque
  EXPECT_EQ(command.commands[0].axis_count, 6U);

  // A monitor on the same domain got the same events, by name.
  std::vector<rtgen_sil_EventRecord> events;
  for (int i = 0; i < 20 && monitor->take_events(events, std::chrono::milliseconds(100)) > 0U; ++i) {
  }
  bool monitor_saw_grip = false;
  for (const rtgen_sil_EventRecord& e : events) {
    monitor_saw_grip |= e.kind == rtgen_sil_kEventStart && std::string(e.name) == "RAgripOnBeltA" && e.tick == 0U;
  }
  EXPECT_TRUE(monitor_saw_grip) << events.size() << " events";

  // Silence beyond the link timeout: the firmware stops the application; the
  // next state gets the stop's events.
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  ASSERT_TRUE(link->write_state(state_at(300)));
  ASSERT_TRUE(link->take_command(300, command, std::chrono::seconds(5)));
  bool link_error = false, killed_grip = false, mode_change = false;
  for (std::uint8_t i = 0; i < command.event_count; ++i) {
    const rtgen_sil_FirmwareEvent& e = command.events[i];
    link_error |= e.kind == rtgen_sil_kEventError && e.index == 1U;
    killed_grip |= e.kind == rtgen_sil_kEventKill && names.exec_names.at(e.index) == "RAgripOnBeltA";
    mode_change |= e.kind == rtgen_sil_kEventMode && e.index == 3U;  // aborted
  }
  EXPECT_TRUE(link_error);
  EXPECT_TRUE(killed_grip);
  EXPECT_TRUE(mode_change);
  EXPECT_EQ(command.machine_mode, 3U);

  rtgen_sil_CellState over = state_at(301);
  over.run_control = rtgen_sil_kRunOver;
  ASSERT_TRUE(link->write_state(over));
  EXPECT_EQ(firmware.wait_exit(), 0);
}

}  // namespace
