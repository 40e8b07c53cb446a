#pragma once

#include <fstream>
#include <optional>
#include <string>

#include "bridge/decision_broadcast.hpp"
#include "scenario/period_watch.hpp"
#include "scenario/run_architecture.hpp"
#include "scenario/standstill_watch.hpp"
#include "scenario/task_ledger.hpp"
#include "trace/event_log.hpp"
#include "trace/trace_recorder.hpp"

namespace mba {

// What a run records of itself, attached to its decision layer: the event
// log, the paper's trace, the task ledger for the summary, the watches on
// Guards' periods and on standing still, and, on the network, the
// broadcast of its decisions. Opens the run's files in `options.out` and
// writes the log's first event (the map and the places).
class RunRecords {
 public:
  RunRecords(const ScenarioSpec& spec, const RunWorld& world, RunArchitecture& architecture, const RunOptions& options);
  RunRecords(const RunRecords&) = delete;
  RunRecords& operator=(const RunRecords&) = delete;

  // A line of the trace, written, flushed and handed to RunOptions::on_row:
  // the recorder's rows, and those that are not a DTW change (the robot
  // going silent).
  void note(const std::string& row);

  const RunOptions& run_options;
  std::ofstream trace_file;
  std::ofstream event_file;
  EventLog log;
  std::optional<DecisionBroadcast> broadcast;
  TaskLedger ledger;
  PeriodWatch guards;
  StandstillWatch standstill;
  TraceRecorder trace;
};

}  // namespace mba
