// Store query latency on a leaderboard of 10,000 finished submissions with 10 metric rows each
// (minADE6 / minFDE6 / MR6 in scopes id, ood and delta, plus id failed_fraction): a page of 50
// at the top and deep in the board, in both orders; token authentication among 1,000 tokens; and
// CreateSubmission (limits checked and the row inserted in one committed transaction).
// Reports p50_ms / p99_ms counters of the per-iteration latency (target p99 <= 5 ms).
//
// The board is bulk-loaded with plain SQL in one transaction into the schema Store::Open created
// (submissions, metric_results and the leaderboard_rows ranking index, as FinishSubmission writes
// them), so that setting it up takes a second rather than 30,000 committed transactions.
#include <benchmark/benchmark.h>
#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "server/store/store.h"

namespace trajbench::store {
namespace {

constexpr int kSubmissions = 10000;
constexpr int kTokens = 1000;
constexpr const char* kSuite = "a2-to-wo-marginal";
constexpr int64_t kNow = 1'700'000'000'000;

std::string BenchPath() {
  return "/tmp/trajbench_store_bench_" + std::to_string(::getpid()) + ".db";
}

void RemoveBenchFiles() {
  for (const char* suffix : {"", "-wal", "-shm"}) std::remove((BenchPath() + suffix).c_str());
}

void Exec(sqlite3* db, const std::string& sql) {
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK) {
    std::fprintf(stderr, "store_bench: %s: %s\n", sql.c_str(), sqlite3_errmsg(db));
    std::abort();
  }
}

void BulkLoad(int64_t user_id) {
  sqlite3* db = nullptr;
  sqlite3_open(BenchPath().c_str(), &db);
  Exec(db, "BEGIN");
  sqlite3_stmt* submission = nullptr;
  sqlite3_prepare_v2(db,
                     "INSERT INTO submissions(id, suite, user_id, kind, status, name, version, "
                     "trained_on, parameter_count, plugin_sha256, plugin_path, config_json, "
                     "metadata_json, created_unix_ms, started_unix_ms, finished_unix_ms, "
                     "predict_ms_p50, predict_ms_p95) VALUES (?, ?, ?, 'plugin', 'finished', "
                     "'model', '1', 'a2-train', 1000, 'sha', '/p.so', '{}', '{}', ?, ?, ?, 1.5, "
                     "3.0)",
                     -1, &submission, nullptr);
  sqlite3_stmt* ranked = nullptr;
  sqlite3_prepare_v2(db,
                     "INSERT INTO leaderboard_rows(suite, scope, metric, value, submission_id) "
                     "VALUES (?, ?, ?, ?, ?)",
                     -1, &ranked, nullptr);
  sqlite3_stmt* metric = nullptr;
  sqlite3_prepare_v2(db,
                     "INSERT INTO metric_results(submission_id, scope, metric, value, ci_low, "
                     "ci_high) VALUES (?, ?, ?, ?, ?, ?)",
                     -1, &metric, nullptr);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> error(0.5, 5.0);
  for (int i = 1; i <= kSubmissions; ++i) {
    sqlite3_reset(submission);
    sqlite3_bind_int64(submission, 1, i);
    sqlite3_bind_text(submission, 2, kSuite, -1, SQLITE_STATIC);
    sqlite3_bind_int64(submission, 3, user_id);
    sqlite3_bind_int64(submission, 4, kNow + i);
    sqlite3_bind_int64(submission, 5, kNow + i);
    sqlite3_bind_int64(submission, 6, kNow + i + 1);
    sqlite3_step(submission);
    const double id_values[3] = {error(random), error(random), error(random) / 5.0};
    const double ood_values[3] = {id_values[0] * 1.3, id_values[1] * 1.4, id_values[2] * 1.2};
    const char* names[3] = {"minADE6", "minFDE6", "MR6"};
    const auto add = [&](const char* scope, const char* name, double value) {
      sqlite3_reset(metric);
      sqlite3_bind_int64(metric, 1, i);
      sqlite3_bind_text(metric, 2, scope, -1, SQLITE_STATIC);
      sqlite3_bind_text(metric, 3, name, -1, SQLITE_STATIC);
      sqlite3_bind_double(metric, 4, value);
      sqlite3_bind_double(metric, 5, value * 0.9);
      sqlite3_bind_double(metric, 6, value * 1.1);
      sqlite3_step(metric);
      sqlite3_reset(ranked);
      sqlite3_bind_text(ranked, 1, kSuite, -1, SQLITE_STATIC);
      sqlite3_bind_text(ranked, 2, scope, -1, SQLITE_STATIC);
      sqlite3_bind_text(ranked, 3, name, -1, SQLITE_STATIC);
      sqlite3_bind_double(ranked, 4, value);
      sqlite3_bind_int64(ranked, 5, i);
      sqlite3_step(ranked);
    };
    for (int m = 0; m < 3; ++m) {
      add("id", names[m], id_values[m]);
      add("ood", names[m], ood_values[m]);
      add("delta", names[m], ood_values[m] - id_values[m]);
    }
    add("id", "failed_fraction", 0.0);
  }
  sqlite3_finalize(submission);
  sqlite3_finalize(metric);
  sqlite3_finalize(ranked);
  Exec(db, "COMMIT");
  Exec(db, "ANALYZE");
  sqlite3_close(db);
}

struct Board {
  std::unique_ptr<Store> store;
  std::vector<std::string> tokens;
  int64_t user_id = 0;
};

Board& TheBoard() {
  static Board* const board = [] {
    RemoveBenchFiles();
    std::atexit(RemoveBenchFiles);
    auto* b = new Board;
    b->store = *Store::Open(BenchPath());
    if (!b->store->UpsertSuite(kSuite, "{}").ok()) std::abort();
    for (int i = 0; i < kTokens; ++i) {
      b->tokens.push_back(*b->store->CreateToken("user" + std::to_string(i % 50), "bench", kNow));
    }
    b->user_id = b->store->Authenticate(b->tokens.front())->user_id;
    BulkLoad(b->user_id);
    return b;
  }();
  return *board;
}

// Nearest-rank percentile in milliseconds.
double PercentileMs(std::vector<double> ms, double q) {
  if (ms.empty()) return 0.0;
  std::sort(ms.begin(), ms.end());
  const size_t rank = static_cast<size_t>(std::ceil(q * static_cast<double>(ms.size())));
  return ms[std::clamp<size_t>(rank, 1, ms.size()) - 1];
}

// Runs `body` once per iteration, timing each call; reports p50 / p99.
template <typename Body>
void TimeEach(benchmark::State& state, Body body) {
  std::vector<double> ms;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    body();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  state.counters["p50_ms"] = PercentileMs(ms, 0.50);
  state.counters["p99_ms"] = PercentileMs(ms, 0.99);
}

// Arguments: offset, ascending (1) or descending (0).
void BM_LeaderboardPage(benchmark::State& state) {
  Board& board = TheBoard();
  LeaderboardQuery query;
  query.suite = kSuite;
  query.scope = "ood";
  query.metric = "minFDE6";
  query.limit = 50;
  query.offset = static_cast<int>(state.range(0));
  query.ascending = state.range(1) != 0;
  TimeEach(state, [&] {
    absl::StatusOr<LeaderboardPage> page = board.store->Leaderboard(query);
    if (!page.ok() || page->total != kSubmissions || page->entries.size() != 50) {
      state.SkipWithError("unexpected leaderboard page");
    }
    benchmark::DoNotOptimize(page);
  });
}
BENCHMARK(BM_LeaderboardPage)
    ->Args({0, 1})
    ->Args({0, 0})
    ->Args({5000, 1})
    ->Args({9950, 1})
    ->Unit(benchmark::kMicrosecond);

void BM_Authenticate(benchmark::State& state) {
  Board& board = TheBoard();
  size_t next = 0;
  TimeEach(state, [&] {
    absl::StatusOr<TokenInfo> info = board.store->Authenticate(board.tokens[next]);
    if (!info.ok()) state.SkipWithError("authentication failed");
    next = (next + 1) % board.tokens.size();
    benchmark::DoNotOptimize(info);
  });
}
BENCHMARK(BM_Authenticate)->Unit(benchmark::kMicrosecond);

void BM_CreateSubmission(benchmark::State& state) {
  Board& board = TheBoard();
  NewSubmission submission;
  submission.suite = kSuite;
  // Another user than the board's owner, so that the per-day count is a short index range.
  submission.user_id = board.store->Authenticate(board.tokens[1])->user_id;
  submission.name = "bench";
  const SubmissionLimits unlimited{1 << 30, 1 << 30};
  TimeEach(state, [&] {
    absl::StatusOr<int64_t> id = board.store->CreateSubmission(submission, unlimited, kNow);
    if (!id.ok()) state.SkipWithError("create failed");
    benchmark::DoNotOptimize(id);
  });
}
BENCHMARK(BM_CreateSubmission)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace trajbench::store
