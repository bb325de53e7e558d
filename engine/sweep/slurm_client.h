// Talking to SLURM through its commands: submitting a batch script with sbatch and listing, with
// squeue, the jobs of a sweep that have not ended.
#pragma once

#include <atomic>
#include <string>
#include <vector>

namespace vtr {

/// Seconds an sbatch or squeue call may take before it is killed (a controller that does not
/// answer makes them retry for minutes).
inline constexpr double kSlurmCommandTimeoutS = 60.0;

/// The job id in sbatch --parsable's answer, "ID" or "ID;CLUSTER" (digits). Throws runtime_error
/// quoting the answer otherwise.
std::string parse_sbatch_job_id(const std::string& answer);

/// Runs `SBATCH --parsable OPTIONS... SCRIPT` (without SBATCH_WAIT and SBATCH_ARRAY_INX in its
/// environment) and returns the job id. Throws runtime_error with sbatch's own message (every
/// line of its stderr) when it refuses the job, and when it does not answer in
/// kSlurmCommandTimeoutS (the job may be submitted all the same). When `stop` becomes true,
/// sbatch is ended (run_program) and runtime_error says so.
std::string sbatch_submit(const std::string& sbatch, const std::vector<std::string>& options,
                          const std::string& script, const std::atomic<bool>* stop = nullptr);

/// One job that squeue lists.
struct QueuedJob {
  std::string id;      ///< squeue's %i: "123", "123_4" or "123_[5-8]" (pending array tasks)
  std::string state;   ///< squeue's %T, e.g. PENDING, RUNNING, COMPLETING
  std::string script;  ///< squeue's %o: the batch script (its command)
};

/// Parses squeue --noheader --format=%i|%T|%o lines. Throws runtime_error on a line that does
/// not have the three fields.
std::vector<QueuedJob> parse_squeue_jobs(const std::string& text);

/// This user's jobs that have not ended (squeue --me, its default states) whose batch script is
/// one of `scripts`. Throws runtime_error with squeue's message when it fails, and when its list
/// is too long to read whole.
std::vector<QueuedJob> queued_jobs_of(const std::string& squeue,
                                      const std::vector<std::string>& scripts);

}  // namespace vtr
