/* A QEMU TCG plugin that counts the guest instructions a program executes:
 * the benchmark's instruction count of the aarch64 build under qemu-aarch64
 * (bench/qemu_count.hpp). Each translation block adds its instruction count
 * to one counter when it runs (an inline add, no callback); at exit the total
 * is written to the file named by the plugin argument out=PATH (stderr when
 * none), as the line "instructions: N".
 *
 *   qemu-aarch64 -L /usr/aarch64-linux-gnu -plugin libartseg_qemu_insn.so,out=F PROGRAM ...
 *
 * Debian 12 ships qemu-user 7.2 with plugin support but not the plugin header
 * (qemu-plugin.h), so the few declarations used are written out below from
 * QEMU's documented plugin API, version 1: QEMU 6.0 to 8.2 load this plugin
 * (Debian 12's 7.2 among them); QEMU 9.0 requires version 2 and 9.1 removed the
 * inline call used here (its replacement is per-vCPU), so a newer qemu refuses
 * it with a message on its standard error (quoted by the benchmark). Guest threads share the counter:
 * artseg's CLI runs one thread (the estimator's search parallel-for is 1 by
 * default), so the count is exact. */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define ARTSEG_QEMU_PLUGIN_EXPORT __attribute__((visibility("default")))

typedef uint64_t qemu_plugin_id_t;
struct qemu_plugin_tb;
struct qemu_info_t;
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 };
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb* tb);
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void* userdata);

/* Provided by qemu (resolved when it loads the plugin). */
void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void* userdata);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb* tb);
void qemu_plugin_register_vcpu_tb_exec_inline(struct qemu_plugin_tb* tb, enum qemu_plugin_op op, void* ptr,
                                              uint64_t imm);

ARTSEG_QEMU_PLUGIN_EXPORT int qemu_plugin_version = 1;

static uint64_t executed_instructions;
static char out_path[4096];

static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb* tb) {
  (void)id;
  qemu_plugin_register_vcpu_tb_exec_inline(tb, QEMU_PLUGIN_INLINE_ADD_U64, &executed_instructions,
                                           (uint64_t)qemu_plugin_tb_n_insns(tb));
}

static void on_exit_write(qemu_plugin_id_t id, void* userdata) {
  (void)id;
  (void)userdata;
  FILE* out = out_path[0] != '\0' ? fopen(out_path, "w") : stderr;
  if (out == NULL) return;
  fprintf(out, "instructions: %llu\n", (unsigned long long)executed_instructions);
  if (out != stderr) fclose(out);
}

ARTSEG_QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const struct qemu_info_t* info, int argc,
                                                  char** argv) {
  (void)info;
  for (int k = 0; k < argc; ++k) {
    if (strncmp(argv[k], "out=", 4) != 0) continue;
    const size_t length = strlen(argv[k] + 4);
    if (length >= sizeof out_path) return -1; /* qemu reports the failed install */
    memcpy(out_path, argv[k] + 4, length + 1);
  }
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
  qemu_plugin_register_atexit_cb(id, on_exit_write, NULL);
  return 0;
}
