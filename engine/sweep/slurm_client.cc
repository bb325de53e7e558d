#include "engine/sweep/slurm_client.h"

#include <algorithm>
#include <stdexcept>

#include "engine/sweep/run_program.h"

namespace vtr {
namespace {

// What a program said on stderr: its non-empty lines joined by " / " (at most 8 lines, 2000
// characters), or its exit status when it said nothing.
std::string message_of(const ProgramOutput& output) {
  std::string message;
  std::size_t start = 0, lines = 0;
  while (start < output.err.size() && lines < 8) {
    const std::size_t end = std::min(output.err.find('\n', start), output.err.size());
    std::string line = output.err.substr(start, end - start);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) message += (lines++ > 0 ? " / " : "") + line;
    start = end + 1;
  }
  if (message.size() > 2000) message = message.substr(0, 2000) + "...";
  if (!message.empty()) return message;
  if (output.exit_code > 128) return "stopped by signal " + std::to_string(output.exit_code - 128);
  return "exit code " + std::to_string(output.exit_code) + ", no message";
}

// Why a call of `program` that ran past kSlurmCommandTimeoutS was killed.
std::string no_answer(const std::string& program) {
  return program + " did not answer in " + std::to_string(static_cast<int>(kSlurmCommandTimeoutS)) +
         " s (is slurmctld reachable? `sinfo` tells)";
}

std::string trimmed(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

}  // namespace

std::string parse_sbatch_job_id(const std::string& answer) {
  const std::string line = trimmed(answer);
  const std::string id = line.substr(0, line.find(';'));
  if (id.empty() || id.size() > 20 || id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sbatch answered '" + line.substr(0, 200) + "' instead of a job id");
  return id;
}

std::string sbatch_submit(const std::string& sbatch, const std::vector<std::string>& options,
                          const std::string& script, const std::atomic<bool>* stop) {
  std::vector<std::string> argv = {sbatch, "--parsable"};
  argv.insert(argv.end(), options.begin(), options.end());
  argv.push_back(script);
  // SBATCH_WAIT would hold the answer back until the job ends; SBATCH_ARRAY_INX would make the
  // collect job an array. Options on the command line outrank the other SBATCH_* variables.
  const ProgramOutput output =
      run_program(argv, kSlurmCommandTimeoutS, {"SBATCH_WAIT", "SBATCH_ARRAY_INX"}, stop);
  if (output.stopped)
    throw std::runtime_error("sbatch was ended by a stop request while it submitted " + script);
  if (output.timed_out)
    throw std::runtime_error(no_answer("sbatch") +
                             "; the job may have been submitted all the same: `squeue --me` "
                             "lists it");
  if (output.exit_code != 0)
    throw std::runtime_error("sbatch refused " + script + ": " + message_of(output));
  try {
    return parse_sbatch_job_id(output.out);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) +
                             (output.err.empty() ? "" : " (it said: " + message_of(output) + ")"));
  }
}

std::vector<QueuedJob> parse_squeue_jobs(const std::string& text) {
  std::vector<QueuedJob> jobs;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string line = trimmed(text.substr(start, end - start));
    start = end + 1;
    if (line.empty()) continue;
    const std::size_t first = line.find('|');
    const std::size_t second = first == std::string::npos ? first : line.find('|', first + 1);
    if (second == std::string::npos)
      throw std::runtime_error("squeue printed '" + line.substr(0, 200) +
                               "', not ID|STATE|COMMAND");
    jobs.push_back({line.substr(0, first), line.substr(first + 1, second - first - 1),
                    line.substr(second + 1)});
  }
  return jobs;
}

std::vector<QueuedJob> queued_jobs_of(const std::string& squeue,
                                      const std::vector<std::string>& scripts) {
  const ProgramOutput output =
      run_program({squeue, "--me", "--noheader", "--format=%i|%T|%o"}, kSlurmCommandTimeoutS);
  if (output.timed_out) throw std::runtime_error(no_answer("squeue"));
  if (output.exit_code != 0) throw std::runtime_error("squeue failed: " + message_of(output));
  if (output.out.size() >= kMaxProgramOutputBytes)
    throw std::runtime_error("squeue --me listed more than " +
                             std::to_string(kMaxProgramOutputBytes >> 20) +
                             " MiB of jobs; cannot check that no job of this sweep is queued");
  std::vector<QueuedJob> mine;
  for (QueuedJob& job : parse_squeue_jobs(output.out))
    if (std::find(scripts.begin(), scripts.end(), job.script) != scripts.end())
      mine.push_back(std::move(job));
  return mine;
}

}  // namespace vtr
