#include "clients/cli/admin_command.h"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "server/rpc/server_state.h"
#include "server/store/store.h"

namespace trajbench::cli {
namespace {

struct AdminRequest {
  std::string db;
  std::string user;
  std::string label;
  int64_t token_id = 0;
  bool json = false;
};

absl::StatusOr<std::unique_ptr<store::Store>> OpenStore(const std::string& path) {
  return store::Store::Open(path);
}

int Fail(const absl::Status& status) {
  std::cerr << "trajbench admin: " << status.message() << "\n";
  return 1;
}

int CreateToken(const AdminRequest& request) {
  absl::StatusOr<std::unique_ptr<store::Store>> db = OpenStore(request.db);
  if (!db.ok()) return Fail(db.status());
  absl::StatusOr<std::string> token =
      (*db)->CreateToken(request.user, request.label, rpc::NowUnixMs());
  if (!token.ok()) return Fail(token.status());
  std::cout << *token << "\n";
  return 0;
}

int RevokeToken(const AdminRequest& request) {
  absl::StatusOr<std::unique_ptr<store::Store>> db = OpenStore(request.db);
  if (!db.ok()) return Fail(db.status());
  if (absl::Status revoked = (*db)->RevokeToken(request.token_id); !revoked.ok()) {
    return Fail(revoked);
  }
  std::cout << "token " << request.token_id << " revoked\n";
  return 0;
}

int ListTokens(const AdminRequest& request) {
  absl::StatusOr<std::unique_ptr<store::Store>> db = OpenStore(request.db);
  if (!db.ok()) return Fail(db.status());
  absl::StatusOr<std::vector<store::TokenInfo>> tokens = (*db)->ListTokens();
  if (!tokens.ok()) return Fail(tokens.status());
  if (request.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (const store::TokenInfo& token : *tokens) {
      rows.push_back({{"id", token.token_id},
                      {"user", token.user},
                      {"label", token.label},
                      {"created_unix_ms", token.created_unix_ms},
                      {"revoked", token.revoked}});
    }
    std::cout << rows.dump(2) << "\n";
    return 0;
  }
  std::cout << "id\tuser\tlabel\tcreated_unix_ms\trevoked\n";
  for (const store::TokenInfo& token : *tokens) {
    std::cout << token.token_id << "\t" << token.user << "\t" << token.label << "\t"
              << token.created_unix_ms << "\t" << (token.revoked ? "yes" : "no") << "\n";
  }
  return 0;
}

}  // namespace

void AddAdminCommand(CLI::App& app, int& exit_code) {
  auto request = std::make_shared<AdminRequest>();
  CLI::App* admin = app.add_subcommand("admin", "Administer a server's database");
  admin->require_subcommand(1);
  CLI::App* token = admin->add_subcommand("token", "Bearer tokens for write calls");
  token->require_subcommand(1);

  CLI::App* create = token->add_subcommand("create", "Create a token (printed once)");
  create->add_option("--db", request->db, "SQLite database")->required();
  create->add_option("--user", request->user, "User name (created when absent)")->required();
  create->add_option("--label", request->label, "What the token is for");
  create->callback([request, &exit_code] { exit_code = CreateToken(*request); });

  CLI::App* revoke = token->add_subcommand("revoke", "Revoke a token");
  revoke->add_option("--db", request->db, "SQLite database")->required();
  revoke->add_option("id", request->token_id, "Token id (see list)")->required();
  revoke->callback([request, &exit_code] { exit_code = RevokeToken(*request); });

  CLI::App* list = token->add_subcommand("list", "List tokens (never their text)");
  list->add_option("--db", request->db, "SQLite database")->required();
  list->add_flag("--json", request->json, "JSON output");
  list->callback([request, &exit_code] { exit_code = ListTokens(*request); });
}

}  // namespace trajbench::cli
