//===- dds_link.cpp - The SIL link over Cyclone DDS -----------------------===//
#include "rtgen_sil/dds_link.hpp"

#include <dds/dds.h>

#include <cstdlib>
#include <array>
#include <cstring>

namespace rtgen_sil {
namespace {

constexpr const char* kStateTopic = "rtgen_sil_state";
constexpr const char* kCommandTopic = "rtgen_sil_command";
constexpr const char* kInfoTopic = "rtgen_sil_firmware_info";
constexpr const char* kEventsTopic = "rtgen_sil_events";

/// A QoS object freed at scope exit.
class Qos {
 public:
  Qos() : qos_(dds_create_qos()) {}
  ~Qos() { dds_delete_qos(qos_); }
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

/// Reliable, keep-last 1, volatile: a tick's state or command; the lock-step
/// exchange never has two in flight, and a late one is worth nothing.
void exchange_qos(dds_qos_t* qos) {
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, DDS_SECS(1));
}

/// Reliable, transient-local: a late joiner still gets the firmware's names.
void info_qos(dds_qos_t* qos) {
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
}

/// Reliable, keep-all: no event may be lost.
void events_qos(dds_qos_t* qos) {
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, DDS_SECS(1));
}

std::string dds_error_text(const char* what, dds_return_t rc) {
  return std::string(what) + ": " + dds_strretcode(rc);
}

dds_entity_t make_waitset(dds_entity_t participant, dds_entity_t reader) {
  const dds_entity_t waitset = dds_create_waitset(participant);
  const dds_entity_t condition = dds_create_readcondition(reader, DDS_ANY_STATE);
  dds_waitset_attach(waitset, condition, condition);
  return waitset;
}

/// Waits on `waitset` for at most `timeout`; true when something is ready.
bool wait_on(dds_entity_t waitset, dds_duration_t timeout) {
  return dds_waitset_wait(waitset, nullptr, 0, timeout) > 0;
}

/// Takes one valid sample into `out`; false when none is there.
template <typename Sample>
bool take_one(dds_entity_t reader, Sample& out) {
  for (;;) {
    void* samples[1] = {&out};
    dds_sample_info_t info{};
    const dds_return_t n = dds_take(reader, samples, &info, 1, 1);
    if (n <= 0) {
      return false;
    }
    if (info.valid_data) {
      return true;
    }
  }
}

bool reader_matched(dds_entity_t reader) {
  dds_subscription_matched_status_t sub{};
  return dds_get_subscription_matched_status(reader, &sub) >= 0 && sub.current_count > 0;
}

bool matched(dds_entity_t writer, dds_entity_t reader) {
  dds_publication_matched_status_t pub{};
  dds_subscription_matched_status_t sub{};
  if (dds_get_publication_matched_status(writer, &pub) < 0 || dds_get_subscription_matched_status(reader, &sub) < 0) {
    return false;
  }
  return pub.current_count > 0 && sub.current_count > 0;
}

void copy_name(char (&to)[65], const std::string& from) {
  std::memset(to, 0, sizeof(to));
  std::strncpy(to, from.c_str(), sizeof(to) - 1U);
}

void fill_names(dds_sequence_string64& seq, std::vector<std::array<char, 65>>& storage,
                const std::vector<std::string>& names) {
  storage.resize(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::memset(storage[i].data(), 0, 65);
    std::strncpy(storage[i].data(), names[i].c_str(), 64);
  }
  seq._maximum = static_cast<std::uint32_t>(names.size());
  seq._length = seq._maximum;
  seq._buffer = reinterpret_cast<char(*)[65]>(storage.data());
  seq._release = false;
}

std::vector<std::string> read_names(const dds_sequence_string64& seq) {
  std::vector<std::string> names;
  for (std::uint32_t i = 0; i < seq._length; ++i) {
    names.emplace_back(seq._buffer[i]);
  }
  return names;
}

}  // namespace

void use_dds_config(const std::string& config_file) {
  if (std::getenv("CYCLONEDDS_URI") == nullptr) {
    const std::string uri = "file://" + config_file;
    setenv("CYCLONEDDS_URI", uri.c_str(), 0);
  }
}

std::unique_ptr<DdsLink> DdsLink::open(std::uint32_t domain, Role role, std::string& error) {
  std::unique_ptr<DdsLink> link(new DdsLink());
  if (!link->create_entities(domain, role, error)) {
    return nullptr;
  }
  return link;
}

bool DdsLink::create_entities(std::uint32_t domain, Role role, std::string& error) {
  participant_ = dds_create_participant(domain, nullptr, nullptr);
  if (participant_ < 0) {
    error = dds_error_text("dds_create_participant (check CYCLONEDDS_URI)", participant_);
    participant_ = 0;
    return false;
  }
  Qos exchange, info, events;
  exchange_qos(exchange.get());
  info_qos(info.get());
  events_qos(events.get());
  state_topic_ = dds_create_topic(participant_, &rtgen_sil_CellState_desc, kStateTopic, exchange.get(), nullptr);
  command_topic_ = dds_create_topic(participant_, &rtgen_sil_Command_desc, kCommandTopic, exchange.get(), nullptr);
  info_topic_ = dds_create_topic(participant_, &rtgen_sil_FirmwareInfo_desc, kInfoTopic, info.get(), nullptr);
  events_topic_ = dds_create_topic(participant_, &rtgen_sil_EventRecord_desc, kEventsTopic, events.get(), nullptr);
  if (state_topic_ < 0 || command_topic_ < 0 || info_topic_ < 0 || events_topic_ < 0) {
    error = dds_error_text("dds_create_topic", state_topic_ < 0 ? state_topic_ : command_topic_);
    return false;
  }
  if (role == Role::kCell) {
    state_writer_ = dds_create_writer(participant_, state_topic_, exchange.get(), nullptr);
    command_reader_ = dds_create_reader(participant_, command_topic_, exchange.get(), nullptr);
    info_reader_ = dds_create_reader(participant_, info_topic_, info.get(), nullptr);
    command_waitset_ = make_waitset(participant_, command_reader_);
    info_waitset_ = make_waitset(participant_, info_reader_);
  } else if (role == Role::kFirmware) {
    command_writer_ = dds_create_writer(participant_, command_topic_, exchange.get(), nullptr);
    state_reader_ = dds_create_reader(participant_, state_topic_, exchange.get(), nullptr);
    info_writer_ = dds_create_writer(participant_, info_topic_, info.get(), nullptr);
    event_writer_ = dds_create_writer(participant_, events_topic_, events.get(), nullptr);
    state_waitset_ = make_waitset(participant_, state_reader_);
  } else {
    event_reader_ = dds_create_reader(participant_, events_topic_, events.get(), nullptr);
    info_reader_ = dds_create_reader(participant_, info_topic_, info.get(), nullptr);
    event_waitset_ = make_waitset(participant_, event_reader_);
    info_waitset_ = make_waitset(participant_, info_reader_);
  }
  const dds_entity_t entities[] = {state_writer_, command_reader_, info_reader_, command_writer_,
                                   state_reader_, info_writer_, event_writer_, event_reader_};
  for (const dds_entity_t e : entities) {
    if (e < 0) {
      error = dds_error_text("dds_create_reader/writer", e);
      return false;
    }
  }
  return true;
}

DdsLink::~DdsLink() {
  if (participant_ > 0) {
    dds_delete(participant_);
  }
}

bool DdsLink::wait_for_peer(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  const dds_entity_t writer = state_writer_ != 0 ? state_writer_ : command_writer_;
  const dds_entity_t reader = command_reader_ != 0 ? command_reader_ : state_reader_;
  while (std::chrono::steady_clock::now() < deadline) {
    if (event_reader_ != 0 ? reader_matched(event_reader_) : matched(writer, reader)) {
      return true;
    }
    dds_sleepfor(DDS_MSECS(2));
  }
  return false;
}

bool DdsLink::write_state(const rtgen_sil_CellState& state) { return dds_write(state_writer_, &state) == DDS_RETCODE_OK; }

bool DdsLink::take_command(std::uint64_t tick, rtgen_sil_Command& out, std::chrono::microseconds timeout) {
  const dds_time_t deadline = dds_time() + DDS_USECS(timeout.count());
  for (;;) {
    while (take_one(command_reader_, out)) {
      if (out.tick == tick) {
        return true;
      }
    }
    const dds_time_t now = dds_time();
    if (now >= deadline || !wait_on(command_waitset_, deadline - now)) {
      return take_one(command_reader_, out) && out.tick == tick;
    }
  }
}

bool DdsLink::take_latest_command(rtgen_sil_Command& out) {
  bool any = false;
  while (take_one(command_reader_, out)) {
    any = true;
  }
  return any;
}

bool DdsLink::take_firmware_info(FirmwareNames& out, std::chrono::milliseconds timeout) {
  if (!wait_on(info_waitset_, DDS_MSECS(timeout.count()))) {
    return false;
  }
  rtgen_sil_FirmwareInfo info{};
  if (!take_one(info_reader_, info)) {
    return false;
  }
  out.application = info.application;
  out.base_period_ns = info.base_period_ns;
  out.exec_names = read_names(info.exec_names);
  out.exec_procedures = read_names(info.exec_procedures);
  out.exec_resources.assign(info.exec_resources._buffer, info.exec_resources._buffer + info.exec_resources._length);
  out.condition_names = read_names(info.condition_names);
  dds_sample_free(&info, &rtgen_sil_FirmwareInfo_desc, DDS_FREE_CONTENTS);
  return true;
}

bool DdsLink::write_command(const rtgen_sil_Command& command) {
  return dds_write(command_writer_, &command) == DDS_RETCODE_OK;
}

bool DdsLink::take_state(rtgen_sil_CellState& out, std::chrono::microseconds timeout) {
  if (take_one(state_reader_, out)) {
    return true;
  }
  return wait_on(state_waitset_, DDS_USECS(timeout.count())) && take_one(state_reader_, out);
}

bool DdsLink::write_firmware_info(const FirmwareNames& names) {
  rtgen_sil_FirmwareInfo info{};
  copy_name(info.application, names.application);
  info.base_period_ns = names.base_period_ns;
  std::vector<std::array<char, 65>> exec_names, procedures, conditions;
  fill_names(info.exec_names, exec_names, names.exec_names);
  fill_names(info.exec_procedures, procedures, names.exec_procedures);
  fill_names(info.condition_names, conditions, names.condition_names);
  std::vector<std::uint16_t> resources = names.exec_resources;
  info.exec_resources._maximum = static_cast<std::uint32_t>(resources.size());
  info.exec_resources._length = info.exec_resources._maximum;
  info.exec_resources._buffer = resources.data();
  info.exec_resources._release = false;
  return dds_write(info_writer_, &info) == DDS_RETCODE_OK;
}

bool DdsLink::write_event(const rtgen_sil_EventRecord& event) { return dds_write(event_writer_, &event) == DDS_RETCODE_OK; }

std::size_t DdsLink::take_events(std::vector<rtgen_sil_EventRecord>& out, std::chrono::milliseconds timeout) {
  std::size_t count = 0;
  rtgen_sil_EventRecord event{};
  if (!take_one(event_reader_, event)) {
    if (!wait_on(event_waitset_, DDS_MSECS(timeout.count())) || !take_one(event_reader_, event)) {
      return 0;
    }
  }
  do {
    out.push_back(event);
    ++count;
  } while (take_one(event_reader_, event));
  return count;
}

}  // namespace rtgen_sil
