#pragma once
// Small RAII and error helpers over the SQLite C API, shared by the scene file's table readers and
// writers (scenefile/*.cpp). Internal to io.
#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace oe::scenefile {

struct DbCloser {
  void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
};
using Db = std::unique_ptr<sqlite3, DbCloser>;
struct StmtFinalizer {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using Stmt = std::unique_ptr<sqlite3_stmt, StmtFinalizer>;

inline std::string dbError(sqlite3* db, const std::string& what) {
  return what + ": " + (db ? sqlite3_errmsg(db) : "no database");
}

inline bool exec(sqlite3* db, const char* sql, std::string* err) {
  char* msg = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &msg) == SQLITE_OK) return true;
  *err = msg ? msg : "unknown SQLite error";
  sqlite3_free(msg);
  return false;
}

inline Stmt prepare(sqlite3* db, const char* sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK) return nullptr;
  return Stmt(s);
}

inline std::string_view columnText(sqlite3_stmt* s, int col) {
  const unsigned char* t = sqlite3_column_text(s, col);
  return t ? std::string_view(reinterpret_cast<const char*>(t), size_t(sqlite3_column_bytes(s, col)))
           : std::string_view();
}

// The first column of the first row of sql, or fallback if there is none.
inline int64_t queryInt(sqlite3* db, const char* sql, int64_t fallback) {
  Stmt s = prepare(db, sql);
  if (!s || sqlite3_step(s.get()) != SQLITE_ROW) return fallback;
  return sqlite3_column_int64(s.get(), 0);
}

}  // namespace oe::scenefile
