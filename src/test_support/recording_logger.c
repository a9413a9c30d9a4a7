/* The recording logger of the test support (feature "test-support"): a real C-variadic
 * fmi2CallbackLogger. It formats the message with vsnprintf, as an importer's logger does,
 * and hands the raw format string and the formatted text to the record function at the
 * start of its componentEnvironment (a Rust `Recorder`). Built by build.rs with the cc crate. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*servo_record_fn)(void *env, const char *instance, int status, const char *category,
                                const char *message, const char *text);

/* The first field of the componentEnvironment this logger expects. */
typedef struct {
  servo_record_fn record;
} servo_recorder_head;

void servo_test_logger(void *env, const char *instance, int status, const char *category,
                       const char *message, ...) {
  char small[512];
  char *text = small;
  va_list ap;
  int n;
  small[0] = '\0';
  if (message != NULL) {
    va_start(ap, message);
    n = vsnprintf(small, sizeof small, message, ap);
    va_end(ap);
    if (n >= (int)sizeof small) {
      char *big = malloc((size_t)n + 1);
      if (big != NULL) {
        va_start(ap, message);
        vsnprintf(big, (size_t)n + 1, message, ap);
        va_end(ap);
        text = big;
      }
    } else if (n < 0) {
      small[0] = '\0';
    }
  }
  if (env != NULL) {
    ((servo_recorder_head *)env)->record(env, instance, status, category, message, text);
  }
  if (text != small) {
    free(text);
  }
}
