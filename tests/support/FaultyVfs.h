#pragma once
// A test SQLite VFS over the platform's own. It counts the writes and syncs of every file SQLite
// opens (database, journal) and can make the Nth of them go wrong, in one of three ways:
//   Fail       the Nth operation reports an I/O error; later ones work (a full disk, a bad sector).
//   Stop       the process "dies" at the Nth operation: it and every later write, sync, truncate
//              and delete do nothing and report an I/O error, so the files stay exactly as a kill
//              there would leave them (a killed process deletes no journal either).
//   PowerLoss  as Stop, and the machine loses power: of the writes not yet synced, those to
//              journals are lost and those to databases reached the disk (an order the disk is
//              free to choose, and the worst one for a rollback journal).
// Installed as SQLite's default VFS, so the code under test needs no hook of its own.
namespace oe::test {

class FaultyVfs {
 public:
  enum class Op { Write, Sync };
  enum class Fault { Fail, Stop, PowerLoss };

  // Registers the VFS as the default (once per process) and returns it, disarmed.
  static FaultyVfs& install();

  // Zeroes the counters; the `n`th (1-based) operation `op` from now goes wrong with `fault`.
  void arm(Op op, int n, Fault fault);
  void reset();  // zeroes the counters, no fault

  int writes() const { return writes_; }
  int syncs() const { return syncs_; }
  bool fired() const { return fired_; }  // the armed operation was reached
  bool stopped() const { return stopped_; }

  // Called by the VFS for every write or sync: true when it must not happen. `powerOff` is set
  // when this one cuts the power (the VFS then drops the journals' unsynced writes).
  bool refuse(Op op, bool* powerOff);

 private:
  int writes_ = 0, syncs_ = 0;
  bool armed_ = false, fired_ = false, stopped_ = false;
  Op op_ = Op::Write;
  int n_ = 0;
  Fault fault_ = Fault::Fail;
};

}  // namespace oe::test
