// `mmgkit batch STUDY -o DIR`: the study's runs on every core of this process, or split across
// the ranks of `mpirun -n N mmgkit batch ...`, with a journal to resume from and one table.
#include "batch_command.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <thread>

#include "batch.h"
#include "mmgkit/database/input_error.h"
#ifdef MMGKIT_HAVE_MPI
#include <mpi.h>
#endif

namespace mmgkit::app::cli {
namespace {

namespace fs = std::filesystem;

volatile std::sig_atomic_t g_interrupted = 0;
// The handlers before ours: a second Ctrl-C goes to them (the output cleanup, which removes
// the temporaries of a commit in progress, then ends the process; the journal keeps the runs).
void (*g_old_int)(int) = SIG_DFL;
void (*g_old_term)(int) = SIG_DFL;
extern "C" void OnInterrupt(int sig) {
  g_interrupted = 1;
  std::signal(sig, sig == SIGINT ? g_old_int : g_old_term);
}

// FNV-1a (64 bit) of the study and its base scenario: a resumed study must be the same.
std::uint64_t Fnv1a(const std::string& s, std::uint64_t h = 0xcbf29ce484222325ull) {
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

// This process's place among MPI ranks: (0, 1) without mpirun.
struct Ranks {
  int rank = 0, size = 1;
  int local = 1;  // ranks on this node (they share its cores)
  bool mpi = false;
};

bool LaunchedByMpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

Ranks StartMpi() {
  Ranks r;
#ifdef MMGKIT_HAVE_MPI
  if (!LaunchedByMpirun()) return r;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &r.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &r.size);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &r.local);
  MPI_Comm_free(&node);
  r.mpi = true;
#else
  // Every rank would run the whole study into the same journals.
  if (LaunchedByMpirun())
    throw UsageError(
        "this mmgkit was built without MPI (install libopenmpi-dev and rebuild): under mpirun "
        "every rank would run the whole study; run it without mpirun (threads)");
#endif
  return r;
}

// Every rank's rows as CSV text, gathered on rank 0 (rank 0's own first).
std::string GatherRows(const Ranks& r, const std::string& mine) {
#ifdef MMGKIT_HAVE_MPI
  if (r.mpi) {
    // MPI counts in int: a rank's rows beyond 2 GiB (about 10^7 rows) cannot be gathered.
    if (mine.size() > static_cast<std::size_t>(std::numeric_limits<int>::max() / 2))
      throw std::runtime_error(
          "this rank's rows exceed 1 GiB: split the study or keep fewer "
          "outputs");
    int n = static_cast<int>(mine.size());
    std::vector<int> sizes(static_cast<std::size_t>(r.size)), offsets(sizes.size());
    MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::string all;
    if (r.rank == 0) {
      long total = 0;
      for (std::size_t i = 0; i < sizes.size(); ++i) {
        offsets[i] = static_cast<int>(total);
        total += sizes[i];
      }
      if (total > std::numeric_limits<int>::max())
        throw std::runtime_error(
            "the gathered rows exceed 2 GiB: split the study or keep fewer "
            "outputs");
      all.resize(static_cast<std::size_t>(total));
    }
    MPI_Gatherv(mine.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0,
                MPI_COMM_WORLD);
    return all;
  }
#endif
  (void)r;
  return mine;
}

void Barrier(const Ranks& r) {
#ifdef MMGKIT_HAVE_MPI
  if (r.mpi) MPI_Barrier(MPI_COMM_WORLD);
#endif
  (void)r;
}

// The largest flag over the ranks (an interrupt on one stops all).
int AnyRank(const Ranks& r, int flag) {
#ifdef MMGKIT_HAVE_MPI
  if (r.mpi) {
    int out = 0;
    MPI_Allreduce(&flag, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return out;
  }
#endif
  (void)r;
  return flag;
}

void StopMpi(const Ranks& r) {
#ifdef MMGKIT_HAVE_MPI
  if (r.mpi) MPI_Finalize();
#endif
  (void)r;
}

[[noreturn]] void AbortMpi(const Ranks& r, const std::string& message, int status) {
  std::cerr << "mmgkit batch (rank " << r.rank << "): " << message << "\n";
#ifdef MMGKIT_HAVE_MPI
  MPI_Abort(MPI_COMM_WORLD, status);
#endif
  std::exit(status);
}

// The rows of every journal file in `dir`. A line torn by a hard kill, or a row whose
// parameters are not its run's (a torn line joined to the next), is dropped and its run done
// again; a run in two journals is taken once.
std::map<long, StudyRow> ReadJournals(const Study& study, const std::string& dir) {
  std::map<long, StudyRow> rows;
  if (!fs::is_directory(dir)) return rows;
  const long total = StudyRunCount(study);
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".csv" || !entry.is_regular_file()) continue;
    std::ifstream in(entry.path());
    if (!in) throw std::runtime_error("cannot read the journal " + entry.path().string());
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::size_t start = 0;
    while (start < text.size()) {
      const std::size_t end = text.find('\n', start);
      if (end == std::string::npos) break;  // torn: no end of line
      const std::optional<StudyRow> r = ParseStudyCsvRow(study, text.substr(start, end - start));
      if (r && r->run >= 0 && r->run < total && r->parameters == StudyRunParameters(study, r->run))
        rows.emplace(r->run, *r);
      start = end + 1;
    }
  }
  return rows;
}

std::string Duration(double s) {
  char b[32];
  if (s < 120)
    std::snprintf(b, sizeof b, "%.0f s", s);
  else if (s < 7200)
    std::snprintf(b, sizeof b, "%.0f min", s / 60);
  else
    std::snprintf(b, sizeof b, "%.1f h", s / 3600);
  return b;
}

}  // namespace

int BatchCommand(const std::vector<std::string>& args) {
  po::options_description o(
      "mmgkit batch STUDY -o DIR [options]\nmany runs of one command or scenario with "
      "parameters varied (a study file, docs/batch.md), on every core, or split across the "
      "ranks of 'mpirun -n N mmgkit batch ...'; writes DIR/results.csv, summary.json, "
      "summary.txt, report.html and the figures; an interrupted study resumes where it stopped "
      "when run again",
      HelpWidth(), HelpWidth() / 2);
  auto add = o.add_options();
  add("help,h", "show this help");
  add("study", po::value<std::string>(), "study file (YAML, mmgkit-study/1)");
  add("output,o", po::value<std::string>(), "output folder (created)");
  add("threads", po::value<int>()->default_value(0, "every core"),
      "threads in this process (per rank under mpirun)");
  add("fresh", "discard the runs a journal in DIR already holds and start again");
  add("quiet,q", "no progress lines");
  const auto parsed = ParseOrHelp(args, o, "study");
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  if (!vm.count("study")) throw UsageError("missing STUDY (a study file)");
  if (!vm.count("output")) throw UsageError("missing -o DIR (the output folder)");
  const int threads = vm["threads"].as<int>();
  if (threads < 0) throw UsageError("--threads must be >= 0");
  const std::string dir = vm["output"].as<std::string>();
  const Study study = ReadStudyFile(vm["study"].as<std::string>());
  const long total = StudyRunCount(study);

  const Ranks ranks = StartMpi();
  const bool lead = ranks.rank == 0;
  const std::string journal_dir = dir + "/journal", series_dir = dir + "/series";
  int lock = -1;  // rank 0 holds the folder while the study runs
  struct Unlock {
    int& fd;
    ~Unlock() {
      if (fd >= 0) ::close(fd);
    }
  } unlock{lock};
  try {
    // Rank 0 checks the folder and the journal's study, then every rank goes on.
    if (lead) {
      if (fs::exists(dir) && !fs::is_directory(dir))
        throw UsageError("-o " + dir + " exists and is not a folder");
      fs::create_directories(journal_dir);
      if (!study.time_series.empty()) fs::create_directories(series_dir);
      // Two studies in one folder would write one journal: the second is refused.
      lock = ::open((journal_dir + "/lock").c_str(), O_RDWR | O_CREAT, 0644);
      if (lock < 0 || ::flock(lock, LOCK_EX | LOCK_NB) != 0)
        throw UsageError("another mmgkit batch is running in " + dir +
                         " (its journal is locked); wait for it, or give another -o folder");
    }
    Barrier(ranks);
    const StudyRunner runner(study, series_dir);
    std::string identity_text;
    {
      std::ostringstream id;
      id << std::hex << Fnv1a(study.text);
      if (!study.scenario.empty()) {
        std::ifstream in(runner.study().scenario, std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        id << "-" << Fnv1a(ss.str());
      }
      identity_text = id.str();
    }
    const std::string identity_path = dir + "/journal/study.txt";
    if (lead) {
      std::ifstream in(identity_path);
      std::string before;
      std::getline(in, before);
      const bool same = before == identity_text;
      if (!before.empty() && !same && !vm.count("fresh"))
        throw UsageError("the journal in " + dir +
                         " is of another study (or the study or its scenario file changed): "
                         "give another -o folder, or --fresh to discard it");
      if (vm.count("fresh") || !same)
        for (const auto& e : fs::directory_iterator(journal_dir))
          if (e.path().filename() != "lock") fs::remove_all(e.path());
      std::ofstream(identity_path) << identity_text << "\n";
    }
    Barrier(ranks);
    const std::map<long, StudyRow> resumed = ReadJournals(study, journal_dir);
    // Threads: every core of this node, shared by the ranks on it.
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int pool = threads ? threads : std::max(1, cores / ranks.local);
    std::vector<long> mine;
    for (long i = ranks.rank; i < total; i += ranks.size)
      if (!resumed.count(i)) mine.push_back(i);
    if (lead) {
      std::fprintf(stderr, "%s: %ld runs", study.name.c_str(), total);
      if (!resumed.empty()) std::fprintf(stderr, ", %zu done before (resumed)", resumed.size());
      std::fprintf(stderr, " on %d thread%s%s\n", pool, pool == 1 ? "" : "s",
                   ranks.size > 1 ? (" x " + std::to_string(ranks.size) + " ranks").c_str() : "");
    }

    // Ctrl-C (SIGINT) or SIGTERM: finish the runs in hand, keep the journal, say how to resume.
    // The handlers before are put back at the end (a program that runs several studies).
    // A signal the caller ignores (nohup) stays ignored.
    g_interrupted = 0;
    g_old_int = std::signal(SIGINT, OnInterrupt);
    g_old_term = std::signal(SIGTERM, OnInterrupt);
    if (g_old_int == SIG_IGN) std::signal(SIGINT, SIG_IGN);
    if (g_old_term == SIG_IGN) std::signal(SIGTERM, SIG_IGN);
    struct RestoreSignals {
      ~RestoreSignals() {
        std::signal(SIGINT, g_old_int);
        std::signal(SIGTERM, g_old_term);
      }
    } restore;
    std::atomic<long> done{0};
    std::atomic<bool> stop{false}, finished{false};
    const auto start = std::chrono::steady_clock::now();
    // Watches for the interrupt, and on rank 0 prints the progress every 5 s.
    const bool show = lead && !vm.count("quiet") && !mine.empty();
    std::thread progress([&] {
      auto last = start;
      while (!finished.load()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        if (g_interrupted) stop.store(true);
        const auto now = std::chrono::steady_clock::now();
        if (!show || now - last < std::chrono::seconds(5)) continue;
        last = now;
        const double t = std::chrono::duration<double>(now - start).count();
        const long d = done.load();
        const double rate = d / t * ranks.size;  // the other ranks assumed as fast
        const long left = static_cast<long>(mine.size()) - d;
        std::fprintf(stderr, "  %ld of %zu runs%s, %.0f runs/s, %s left\n", d, mine.size(),
                     ranks.size > 1 ? " on rank 0" : "", rate,
                     rate > 0 ? Duration(left * ranks.size / rate).c_str() : "?");
      }
    });
    std::vector<StudyRow> rows;
    try {
      rows = RunStudyRuns(runner, mine, pool, journal_dir + "/rank" + std::to_string(ranks.rank),
                          done, stop);
    } catch (...) {
      finished.store(true);
      progress.join();
      throw;
    }
    finished.store(true);
    progress.join();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int interrupted = AnyRank(ranks, stop.load() ? 1 : 0);

    std::string mine_text;
    for (const StudyRow& r : rows) mine_text += StudyCsvRow(r);
    const std::string gathered = GatherRows(ranks, mine_text);
    int status = 0;
    if (lead) {
      std::map<long, StudyRow> all = resumed;
      std::size_t start_line = 0;
      while (start_line < gathered.size()) {
        const std::size_t end = gathered.find('\n', start_line);
        const std::optional<StudyRow> r =
            ParseStudyCsvRow(study, gathered.substr(start_line, end - start_line));
        if (!r) throw std::logic_error("a gathered row does not read back");
        all.emplace(r->run, *r);
        start_line = end + 1;
      }
      std::vector<StudyRow> table;
      for (auto& [run, r] : all) table.push_back(std::move(r));
      const long ran = static_cast<long>(table.size() - resumed.size());
      std::fprintf(stderr, "  %ld runs in %s (%.0f runs/s)\n", ran, Duration(seconds).c_str(),
                   seconds > 0 ? ran / seconds : 0.0);
      const StudySummary summary = SummariseStudy(study, table);
      OutputSet out;
      std::string csv = StudyCsvHeader(study);
      for (const StudyRow& r : table) csv += StudyCsvRow(r);
      out.Add(dir + "/results.csv", csv);
      out.Add(dir + "/summary.json", Dump(summary.json));
      out.Add(dir + "/summary.txt", summary.text);
      const auto figures = StudyFigures(study, table);
      for (const auto& [file, svg] : figures) out.Add(dir + "/" + file, svg);
      out.Add(dir + "/report.html", StudyReportHtml(study, summary, figures));
      out.Commit();
      std::cout << summary.text;
      if (interrupted && static_cast<long>(table.size()) < total) {
        std::cerr << "mmgkit batch: interrupted after " << table.size() << " of " << total
                  << " runs; the table holds those. Run the same command again to resume.\n";
        status = 130;
      } else {
        std::cout << "wrote " << dir << "/results.csv, summary.json, summary.txt, report.html\n";
      }
    }
    StopMpi(ranks);
    return ranks.rank == 0 ? status : (interrupted ? 130 : 0);
  } catch (const std::exception& e) {
    if (!ranks.mpi) throw;
    // One rank's error would leave the others waiting: say it and end them all.
    AbortMpi(ranks, e.what(), dynamic_cast<const UsageError*>(&e) ? 2 : 1);
  }
}

}  // namespace mmgkit::app::cli
