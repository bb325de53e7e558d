#include "engine/sweep/slurm_job_scripts.h"

#include <algorithm>
#include <regex>
#include <sstream>

#include "engine/input_error.h"

namespace vtr {
namespace {

// Options vtr sets in the scripts or on the sbatch command line itself, and those that would keep
// sbatch from answering with a job id (long name, short letter, what to use instead).
struct OwnOption {
  const char* name;
  char letter;
  bool set_by_vtr;  // false: refused for what it would do to the submission
  const char* instead;
};
const OwnOption kOwnOptions[] = {
    {"array", 'a', true, "--array N (tasks) and --max-running M of vtr sweep"},
    {"dependency", 'd', true, "nothing: the collect job waits for the array itself"},
    {"output", 'o', true, "nothing: the logs go to SWEEP_DIR/slurm/logs"},
    {"job-name", 'J', true, "nothing: the jobs are vtr-sweep-NAME and vtr-collect-NAME"},
    {"cpus-per-task", 'c', true, "--cpus-per-task of vtr sweep"},
    {"partition", 'p', true, "--partition of vtr sweep"},
    {"time", 't', true, "--time of vtr sweep"},
    {"parsable", '\0', true, "nothing: vtr reads the job id itself"},
    {"wrap", '\0', true, "nothing: vtr writes the scripts"},
    {"wait", 'W', false, "squeue to watch the jobs: vtr needs the job id at once"},
    {"test-only", '\0', false, "--dry-run of vtr sweep"},
    {"help", 'h', false, "`sbatch --help` itself"},
    {"usage", '\0', false, "`sbatch --usage` itself"},
    {"version", 'V', false, "`sbatch --version` itself"},
    {"clusters", 'M', false,
     "the cluster's own submit host: the check for queued jobs of the sweep sees one cluster"},
};
// sbatch's short options that take no value: in a bundle like -vc2 the next letter is another
// option; after any other letter the rest of the word is that option's value.
const std::string kShortFlags = "HhOQsVvW";

// The DIR part of a log path with its '%' doubled (sbatch expands %A, %a, %j, ... in --output).
std::string percent_escaped(const std::string& dir) {
  std::string text;
  for (const char c : dir) text += c == '%' ? std::string("%%") : std::string(1, c);
  return text;
}

// An option word as a #SBATCH line's words: --key="value with spaces" when it has spaces.
std::string sbatch_words(const std::string& arg) {
  if (arg.find_first_of(" \t") == std::string::npos) return arg;
  const std::size_t equals = arg.find('=');
  return arg.substr(0, equals + 1) + "\"" + arg.substr(equals + 1) + "\"";
}

[[noreturn]] void refuse_own(const std::string& arg, const OwnOption& own) {
  throw_option_error("--sbatch-arg",
                     "'" + arg + "' sets --" + own.name +
                         (own.set_by_vtr      ? ", which vtr sets itself"
                          : own.letter == 'M' ? ", which would send the jobs to another cluster"
                                              : ", which would keep sbatch from answering with "
                                                "a job id") +
                         "; use " + own.instead);
}

void validate_sbatch_arg(const std::string& arg) {
  const std::string key = "--sbatch-arg";
  if (arg.size() < 2 || arg[0] != '-')
    throw_option_error(key, "'" + arg +
                                "' is not an sbatch option (it must start with '-'; write an "
                                "option and its value as one word: -Aproj or --account=proj)");
  if (arg.find_first_of("\n\r\"'\\") != std::string::npos)
    throw_option_error(key, "'" + arg +
                                "' holds a newline, a quote or a backslash, which a #SBATCH "
                                "line cannot carry");
  const bool is_long = arg.compare(0, 2, "--") == 0;
  const std::size_t equals = arg.find('=');
  const std::size_t space = arg.find_first_of(" \t");
  if (space != std::string::npos && (!is_long || equals == std::string::npos || space < equals))
    throw_option_error(key, "'" + arg +
                                "' has a space outside --key=value; write it as one "
                                "--key=value word, e.g. --sbatch-arg=--account=proj");
  if (is_long) {
    // sbatch takes any unambiguous prefix of a long option (getopt_long): --arr is --array.
    const std::string name =
        arg.substr(2, equals == std::string::npos ? std::string::npos : equals - 2);
    if (name.empty()) throw_option_error(key, "'" + arg + "' names no option");
    for (const OwnOption& own : kOwnOptions)
      if (std::string(own.name).compare(0, name.size(), name) == 0) refuse_own(arg, own);
    return;
  }
  // Short letters, bundled as getopt reads them: -vc2 is -v -c 2.
  for (std::size_t i = 1; i < arg.size(); ++i) {
    for (const OwnOption& own : kOwnOptions)
      if (own.letter != '\0' && arg[i] == own.letter) refuse_own(arg, own);
    if (kShortFlags.find(arg[i]) == std::string::npos) break;  // the rest is its value
  }
}

// The options both jobs share after their own: partition, time, the user's extra options.
void add_common_directives(const SlurmJobOptions& options, std::vector<std::string>& words) {
  if (!options.partition.empty()) words.push_back("--partition=" + options.partition);
  if (!options.time_limit.empty()) words.push_back("--time=" + options.time_limit);
  words.insert(words.end(), options.sbatch_args.begin(), options.sbatch_args.end());
}

std::string directive_lines(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text += "#SBATCH " + sbatch_words(word) + "\n";
  return text;
}

}  // namespace

void validate_slurm_options(const SlurmJobOptions& options) {
  if (options.array_tasks < 0 || options.array_tasks > kMaxSlurmArrayTasks)
    throw_option_error("--array", "expected a task count from 1 to " +
                                      std::to_string(kMaxSlurmArrayTasks) + "; got " +
                                      std::to_string(options.array_tasks));
  if (options.cpus_per_task < 1 || options.cpus_per_task > kMaxSlurmCpusPerTask)
    throw_option_error("--cpus-per-task", "expected a CPU count from 1 to " +
                                              std::to_string(kMaxSlurmCpusPerTask) + "; got " +
                                              std::to_string(options.cpus_per_task));
  if (options.max_running < 0 || options.max_running > kMaxSlurmArrayTasks)
    throw_option_error("--max-running", "expected a task count from 1 to " +
                                            std::to_string(kMaxSlurmArrayTasks) + "; got " +
                                            std::to_string(options.max_running));
  static const std::regex time_format(
      R"(([0-9]{1,7}(:[0-9]{1,7}){0,2})|([0-9]{1,5}-[0-9]{1,7}(:[0-9]{1,7}){0,2})|UNLIMITED|INFINITE)");
  if (!options.time_limit.empty() && !std::regex_match(options.time_limit, time_format))
    throw_option_error("--time",
                       "expected SLURM's MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM or "
                       "D-HH:MM:SS (e.g. 02:00:00); got '" +
                           options.time_limit + "'");
  static const std::regex partition_format(
      R"([A-Za-z0-9_][A-Za-z0-9_.-]*(,[A-Za-z0-9_][A-Za-z0-9_.-]*)*)");
  if (!options.partition.empty() && !std::regex_match(options.partition, partition_format))
    throw_option_error("--partition",
                       "expected partition names (A-Z, a-z, 0-9, '_', '.', '-', "
                       "not first; several separated by commas); got '" +
                           options.partition + "'");
  for (const std::string& arg : options.sbatch_args) validate_sbatch_arg(arg);
}

void validate_slurm_path(const std::string& path, const std::string& key) {
  if (path.find_first_of("\n\r\"\\") != std::string::npos)
    throw_option_error(key, "'" + path +
                                "' holds a newline, a double quote or a backslash, which the "
                                "SLURM scripts cannot carry; choose another path");
}

int slurm_array_tasks(const SlurmJobOptions& options, std::size_t runs) {
  const std::size_t wanted = options.array_tasks > 0
                                 ? static_cast<std::size_t>(options.array_tasks)
                                 : static_cast<std::size_t>(kMaxSlurmArrayTasks);
  return static_cast<int>(std::max<std::size_t>(1, std::min(wanted, runs)));
}

std::vector<std::string> slurm_array_directives(const SlurmSweepPaths& paths,
                                                const SlurmJobOptions& options) {
  std::vector<std::string> words = {
      "--job-name=vtr-sweep-" + paths.sweep_name,
      "--output=" + percent_escaped(paths.sweep_dir + "/slurm/logs") + "/array-%A_%a.log",
      "--cpus-per-task=" + std::to_string(options.cpus_per_task)};
  add_common_directives(options, words);
  return words;
}

std::vector<std::string> slurm_collect_directives(const SlurmSweepPaths& paths,
                                                  const SlurmJobOptions& options) {
  std::vector<std::string> words = {
      "--job-name=vtr-collect-" + paths.sweep_name,
      "--output=" + percent_escaped(paths.sweep_dir + "/slurm/logs") + "/collect-%j.log",
      "--cpus-per-task=1"};
  add_common_directives(options, words);
  return words;
}

std::string slurm_array_script(const SlurmSweepPaths& paths, const SlurmJobOptions& options,
                               int tasks) {
  const std::string count = std::to_string(tasks);
  const std::string script = paths.sweep_dir + "/slurm/array.sbatch";
  std::ostringstream text;
  text << "#!/usr/bin/env bash\n"
       << "# Sweep " << paths.sweep_name << " on SLURM, written by `vtr sweep --slurm`: task I of\n"
       << "# this job array runs shard I/" << count << " of the sweep into the sweep directory,\n"
       << "# $SLURM_CPUS_PER_TASK runs at a time. Complete runs are skipped, so submitting again\n"
       << "# resumes. By hand: sbatch --array=1-" << count << " " << script << "\n"
       << "# (vtr also gives these #SBATCH options on sbatch's command line, where they outrank\n"
       << "# SBATCH_* variables of the environment; by hand, those variables win).\n"
       << directive_lines(slurm_array_directives(paths, options)) << "set -euo pipefail\n"
       << ": \"${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=1-" << count << "}\"\n"
       << "exec " << shell_quoted(paths.vtr_binary) << " sweep " << shell_quoted(paths.sweep_file)
       << " --out " << shell_quoted(paths.sweep_dir)
       << " --jobs \"${SLURM_CPUS_PER_TASK:-1}\" --shard \"$SLURM_ARRAY_TASK_ID/" << count
       << "\"\n";
  return text.str();
}

std::string slurm_collect_script(const SlurmSweepPaths& paths, const SlurmJobOptions& options) {
  std::ostringstream text;
  text << "#!/usr/bin/env bash\n"
       << "# Sweep " << paths.sweep_name << " on SLURM, written by `vtr sweep --slurm`: rebuilds\n"
       << "# results.csv from every complete run once the array job has ended (submitted with\n"
       << "# --dependency=afterany:ARRAY_JOB). Exit 1 when some run is not complete.\n"
       << directive_lines(slurm_collect_directives(paths, options)) << "set -euo pipefail\n"
       << "exec " << shell_quoted(paths.vtr_binary) << " collect " << shell_quoted(paths.sweep_dir)
       << "\n";
  return text.str();
}

std::string slurm_array_ranges(const std::vector<int>& tasks) {
  std::string text;
  for (std::size_t i = 0; i < tasks.size();) {
    std::size_t j = i;
    while (j + 1 < tasks.size() && tasks[j + 1] == tasks[j] + 1) ++j;
    if (!text.empty()) text += ",";
    text += std::to_string(tasks[i]);
    if (j > i) text += "-" + std::to_string(tasks[j]);
    i = j + 1;
  }
  return text;
}

std::string slurm_array_value(const std::vector<int>& tasks, int max_running) {
  const std::string ranges = slurm_array_ranges(tasks);
  return max_running > 0 ? ranges + "%" + std::to_string(max_running) : ranges;
}

std::vector<int> shards_holding(const std::vector<std::size_t>& runs, int tasks) {
  std::vector<int> shards;
  for (const std::size_t run : runs)
    shards.push_back(static_cast<int>(run % static_cast<std::size_t>(tasks)) + 1);
  std::sort(shards.begin(), shards.end());
  shards.erase(std::unique(shards.begin(), shards.end()), shards.end());
  return shards;
}

std::string shell_quoted(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace vtr
