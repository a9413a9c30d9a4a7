/* An allocator that never touches or reuses freed memory, for LD_PRELOAD (scripts/memcheck.sh
 * runs tools/memcheck/freed_pointers.c under it).
 *
 * Every block comes from one mapping, handed out in order (a bump pointer) and never given
 * back: free() does nothing, realloc() copies into a new block and leaves the old one as it
 * was. So after fmi2FreeInstance / fmi2FreeFMUstate the freed object's bytes stay exactly
 * what the library's drop code left in them, and a call on the freed pointer sees whether
 * the library cleared its cookie (nothing else can have overwritten it). Not for production:
 * the memory only grows (ARENA bytes at most).
 */
#define _GNU_SOURCE
#include <errno.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#define ARENA ((size_t)1 << 30)
#define HEADER 16

static char *arena;
static size_t top;

static char *base(void) {
    char *a = __atomic_load_n(&arena, __ATOMIC_ACQUIRE);
    if (a) return a;
    char *m = mmap(NULL, ARENA, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE,
                   -1, 0);
    if (m == MAP_FAILED) {
        static const char msg[] = "nofree: mmap of the arena failed\n";
        (void)!write(2, msg, sizeof msg - 1);
        _exit(99);
    }
    char *expected = NULL;
    if (!__atomic_compare_exchange_n(&arena, &expected, m, 0, __ATOMIC_ACQ_REL, __ATOMIC_ACQUIRE)) {
        munmap(m, ARENA);
        return expected;
    }
    return m;
}

static int in_arena(const void *p) {
    const char *a = __atomic_load_n(&arena, __ATOMIC_ACQUIRE);
    return a && (const char *)p >= a && (const char *)p < a + ARENA;
}

/* A fresh block of `size` bytes aligned to `align` (a power of two), its size stored in the
 * 8 bytes before it. Fresh memory of an anonymous mapping is zero. */
static void *block(size_t size, size_t align) {
    if (align < HEADER) align = HEADER;
    if (size > ARENA) {
        errno = ENOMEM;
        return NULL;
    }
    size_t need = (size + align + HEADER + 15) & ~(size_t)15;
    char *a = base();
    size_t off = __atomic_fetch_add(&top, need, __ATOMIC_RELAXED);
    if (off + need > ARENA) {
        errno = ENOMEM;
        return NULL;
    }
    uintptr_t start = (uintptr_t)(a + off) + HEADER;
    uintptr_t user = (start + align - 1) & ~(uintptr_t)(align - 1);
    ((size_t *)user)[-1] = size;
    return (void *)user;
}

void *malloc(size_t size) { return block(size, 16); }

void free(void *p) { (void)p; /* never touched, never reused */ }

void *calloc(size_t n, size_t size) {
    if (size && n > SIZE_MAX / size) {
        errno = ENOMEM;
        return NULL;
    }
    return block(n * size, 16); /* never reused: still zero */
}

void *realloc(void *p, size_t size) {
    if (!p) return block(size, 16);
    void *q = block(size, 16);
    if (!q) return NULL;
    /* blocks of the dynamic loader's start-up allocator are not ours: their size is not
     * known, copy what is asked (they are small and followed by mapped memory) */
    size_t old = in_arena(p) ? ((size_t *)p)[-1] : size;
    memcpy(q, p, old < size ? old : size);
    return q;
}

void *reallocarray(void *p, size_t n, size_t size) {
    if (size && n > SIZE_MAX / size) {
        errno = ENOMEM;
        return NULL;
    }
    return realloc(p, n * size);
}

int posix_memalign(void **out, size_t align, size_t size) {
    if (align < sizeof(void *) || (align & (align - 1))) return EINVAL;
    void *p = block(size, align);
    if (!p) return ENOMEM;
    *out = p;
    return 0;
}

void *aligned_alloc(size_t align, size_t size) { return block(size, align ? align : 16); }
void *memalign(size_t align, size_t size) { return block(size, align ? align : 16); }
void *valloc(size_t size) { return block(size, 4096); }
void *pvalloc(size_t size) { return block((size + 4095) & ~(size_t)4095, 4096); }
size_t malloc_usable_size(void *p) { return p && in_arena(p) ? ((size_t *)p)[-1] : 0; }
