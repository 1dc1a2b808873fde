/*
 * files.c - a document as the files of an output set: which backend
 * renders which format, and how pages are split into files; and a batch
 * of documents rendered on several threads.
 *
 * A batch renders each file (a PNG page, a PDF, an SVG page) as a job of
 * its own.  Jobs are taken in the order they were queued by the worker
 * threads, each with a font map of its own (Pango's font maps are not
 * shared between threads; cairo is safe per surface, fontconfig's
 * configuration is shared), and, in dl_batch_finish(), by the caller
 * with the program's font map.  The files go into the output set in the
 * order they were queued, whoever rendered them: the bytes and the set
 * are those of a serial run.  With one job no thread is started and each
 * file is rendered when it is queued.
 */
#define _GNU_SOURCE /* sched_getaffinity, CPU_COUNT */
#include "render/render.h"
#include "render/internal.h"

#include <pthread.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int dl_parse_formats(const char *s, int *out)
{
	*out = 0;
	char buf[64];
	if (strlen(s) >= sizeof buf)
		return -1;
	snprintf(buf, sizeof buf, "%s", s);
	char *save = NULL;
	for (char *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
		if (!strcmp(tok, "png"))
			*out |= DL_PNG;
		else if (!strcmp(tok, "pdf"))
			*out |= DL_PDF;
		else if (!strcmp(tok, "svg"))
			*out |= DL_SVG;
		else
			return -1;
	}
	return *out ? 0 : -1;
}

/* One file of a document: the format, the page (PNG, SVG), its bytes. */
typedef struct job {
	const dl_doc *doc;
	int format, page;
	double dpi;
	char path[4096], group[64];
	unsigned char *bytes;
	size_t n;
	int rc, taken;
	size_t cost; /* bytes of raster it holds while it runs */
	wh_diag d;
} job;

static void run_job(job *j)
{
	dl_doc one = *j->doc; /* page pg alone, for the SVG */
	one.pages = j->doc->pages + j->page;
	one.n_pages = 1;
	j->rc = j->format == DL_PNG
			? dl_render_png(j->doc, j->page, j->dpi, &j->bytes, &j->n, &j->d)
		: j->format == DL_SVG
			? dl_render_vector(&one, DL_SVG, &j->bytes, &j->n, &j->d)
			: dl_render_vector(j->doc, DL_PDF, &j->bytes, &j->n, &j->d);
}

struct dl_batch {
	pthread_mutex_t mu;
	pthread_cond_t more;  /* a job queued, or the batch closed */
	job **jobs;           /* in the order queued */
	int n, cap, next;     /* next: the first job no one has taken */
	dl_doc **docs;        /* the documents, owned until the end */
	int n_docs;
	pthread_t *threads;
	int n_threads, want_threads, closed;
	size_t in_flight;     /* the cost of the jobs running: whole bytes,
				 so that it is 0 again when they have ended */
};

/*
 * The raster the running jobs may hold together: a job starts when the
 * others running and it stay within this, or when it runs alone.  The
 * sample's A2 poster at 150 dpi (35 MB) then rasterises beside vector
 * work only, two A4 cards (9 MB each) side by side: run's peak memory
 * stays near a serial run's.
 */
#define RASTER_BUDGET ((size_t)40 * 1024 * 1024)

dl_batch *dl_batch_new(int jobs)
{
	dl_batch *b = wh_xcalloc(1, sizeof *b);
	pthread_mutex_init(&b->mu, NULL);
	pthread_cond_init(&b->more, NULL);
	b->want_threads = jobs > 1 ? jobs - 1 : 0;
	b->threads = wh_xcalloc((size_t)b->want_threads + 1, sizeof *b->threads);
	return b;
}

/* The first job nobody has taken that the raster budget lets start, or
 * NULL when none is left; while the batch is open (or a job waits for
 * the budget) wait for one when `wait`. */
static job *take(dl_batch *b, int wait)
{
	pthread_mutex_lock(&b->mu);
	job *j = NULL;
	for (;;) {
		int left = 0;
		for (int i = b->next; i < b->n && !j; i++) {
			job *c = b->jobs[i];
			left |= !c->taken;
			if (!c->taken &&
			    (b->in_flight == 0 || b->in_flight + c->cost <= RASTER_BUDGET))
				j = c;
		}
		if (j || !wait || (!left && b->closed))
			break;
		pthread_cond_wait(&b->more, &b->mu);
	}
	if (j) {
		j->taken = 1;
		b->in_flight += j->cost;
		while (b->next < b->n && b->jobs[b->next]->taken)
			b->next++;
	}
	pthread_mutex_unlock(&b->mu);
	return j;
}

/* Run j, then give its share of the budget back. */
static void run_taken(dl_batch *b, job *j)
{
	run_job(j);
	pthread_mutex_lock(&b->mu);
	b->in_flight -= j->cost;
	pthread_cond_broadcast(&b->more);
	pthread_mutex_unlock(&b->mu);
}

static void *worker(void *arg)
{
	dl_batch *b = arg;
	dl_fonts_thread_begin();
	for (job *j; (j = take(b, 1));)
		run_taken(b, j);
	dl_fonts_thread_end();
	return NULL;
}

/* Queue the files of doc; owned: the batch frees it at the end. */
static void add(dl_batch *b, dl_doc *doc, int owned, const char *dir,
		const char *base, int formats, double dpi)
{
	static const struct {
		int f;
		const char *ext;
	} kinds[] = {{DL_PNG, "png"}, {DL_PDF, "pdf"}, {DL_SVG, "svg"}};
	const dl_doc *own = doc;
	if (owned) {
		b->docs = wh_xrealloc(b->docs, (size_t)(b->n_docs + 1) * sizeof *b->docs);
		b->docs[b->n_docs++] = doc;
	}
	for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
		if (!(formats & kinds[k].f))
			continue;
		int pages = kinds[k].f == DL_PDF ? 1 : own->n_pages;
		for (int pg = 0; pg < pages; pg++) {
			job *j = wh_xcalloc(1, sizeof *j);
			*j = (job){.doc = own, .format = kinds[k].f, .page = pg, .dpi = dpi};
			if (kinds[k].f == DL_PNG)
				j->cost = (size_t)(4 * own->pages[pg].w_pt *
						   own->pages[pg].h_pt * (dpi / 72) *
						   (dpi / 72));
			wh_diag_init(&j->d);
			if (pages > 1)
				snprintf(j->path, sizeof j->path, "%s/%s-%d.%s", dir, base,
					 pg + 1, kinds[k].ext);
			else
				snprintf(j->path, sizeof j->path, "%s/%s.%s", dir, base,
					 kinds[k].ext);
			snprintf(j->group, sizeof j->group, "%s", base);
			pthread_mutex_lock(&b->mu);
			if (b->n == b->cap) {
				b->cap = b->cap ? 2 * b->cap : 16;
				b->jobs = wh_xrealloc(b->jobs, (size_t)b->cap * sizeof *b->jobs);
			}
			b->jobs[b->n++] = j;
			pthread_cond_signal(&b->more);
			pthread_mutex_unlock(&b->mu);
			if (!b->want_threads) /* serial: now, in order */
				run_taken(b, take(b, 0));
		}
	}
	/* the workers start with the first job, one less than the jobs:
	 * the caller renders too, in dl_batch_finish */
	while (b->n_threads < b->want_threads &&
	       pthread_create(&b->threads[b->n_threads], NULL, worker, b) == 0)
		b->n_threads++;
	b->want_threads = b->n_threads;
}

void dl_batch_add(dl_batch *b, dl_doc *doc, const char *dir, const char *base,
		  int formats, double dpi)
{
	dl_doc *own = wh_xmalloc(sizeof *own);
	*own = *doc; /* the batch's now; the caller's is left empty */
	doc->pages = NULL;
	doc->n_pages = doc->cap = 0;
	add(b, own, 1, dir, base, formats, dpi);
}

int dl_batch_finish(dl_batch *b, wh_out *o, wh_diag *d)
{
	pthread_mutex_lock(&b->mu);
	b->closed = 1;
	pthread_cond_broadcast(&b->more);
	pthread_mutex_unlock(&b->mu);
	if (!o) { /* dropped: nothing more to render */
		pthread_mutex_lock(&b->mu);
		for (int i = b->next; i < b->n; i++)
			b->jobs[i]->taken = 1;
		b->next = b->n;
		pthread_mutex_unlock(&b->mu);
	}
	for (job *j; o && (j = take(b, 1));)
		run_taken(b, j);
	for (int i = 0; i < b->n_threads; i++)
		pthread_join(b->threads[i], NULL);
	int rc = 0;
	for (int i = 0; i < b->n; i++) {
		job *j = b->jobs[i];
		if (o && rc == 0 && j->rc < 0) {
			/* what the job said, in queue order (render errors only) */
			for (const char *p = j->d.text; p && *p;) {
				const char *nl = strchr(p, '\n');
				int len = nl ? (int)(nl - p) : (int)strlen(p);
				wh_diag_error(d, NULL, 0, 0, "%.*s", len, p);
				p += len + (nl != NULL);
			}
			rc = -1;
		}
		if (o && rc == 0 && j->bytes &&
		    wh_out_add(o, j->path, j->group, j->bytes, j->n, d) < 0)
			rc = -1;
		free(j->bytes);
		wh_diag_free(&j->d);
		free(j);
	}
	for (int i = 0; i < b->n_docs; i++) {
		dl_doc_free(b->docs[i]);
		free(b->docs[i]);
	}
	free(b->docs);
	free(b->jobs);
	free(b->threads);
	pthread_cond_destroy(&b->more);
	pthread_mutex_destroy(&b->mu);
	free(b);
	return o ? rc : 0;
}

int dl_render_files(const dl_doc *doc, const char *dir, const char *base,
		    int formats, double dpi, wh_out *o, wh_diag *d)
{
	dl_batch *b = dl_batch_new(1); /* serial, the document borrowed */
	add(b, (dl_doc *)doc, 0, dir, base, formats, dpi);
	return dl_batch_finish(b, o, d);
}

int dl_jobs(void)
{
	/* the CPUs this process may run on (affinity, cpusets), not all
	 * the machine's */
	long cpus = sysconf(_SC_NPROCESSORS_ONLN);
	cpu_set_t set;
	if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0)
		cpus = CPU_COUNT(&set);
	if (cpus < 1)
		cpus = 1;
	const char *e = getenv("WHEELHOUSE_JOBS");
	char *end;
	long want = e && *e ? strtol(e, &end, 10) : cpus;
	if (!e || !*e || *end || want < 1 || want > cpus)
		want = cpus;
	return (int)(want > 64 ? 64 : want);
}
