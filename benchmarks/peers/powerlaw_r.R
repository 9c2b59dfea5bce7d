# R poweRlaw (Gillespie 2015; Debian r-cran-powerlaw) on the same data as gouge-stats:
# continuous fit with xmin scan on fires.txt, discrete fit and bootstrap on words.txt.
# Usage: Rscript powerlaw_r.R DATA_DIR SETS THREADS    (called by powerlaw_r.sh)
suppressPackageStartupMessages(library(poweRlaw))
args <- commandArgs(trailingOnly = TRUE)
dir <- args[1]; sets <- as.integer(args[2]); threads <- as.integer(args[3])
seconds <- function(expr) { t0 <- proc.time()[["elapsed"]]; force(expr); proc.time()[["elapsed"]] - t0 }

fires <- scan(file.path(dir, "fires.txt"), quiet = TRUE)
m <- conpl$new(fires)
t_fires <- seconds(est <- estimate_xmin(m, xmax = Inf))
m$setXmin(est)
cat(sprintf("R fires_fit seconds=%.4f xmin=%.6g alpha=%.6f ks=%.6f n_tail=%d\n",
            t_fires, est$xmin, est$pars, est$gof, sum(fires >= est$xmin)))

words <- scan(file.path(dir, "words.txt"), quiet = TRUE)
w <- displ$new(words)
t_words <- seconds(ew <- estimate_xmin(w, xmax = Inf))
w$setXmin(ew)
cat(sprintf("R words_fit seconds=%.4f xmin=%.6g alpha=%.6f ks=%.6f\n", t_words, ew$xmin, ew$pars, ew$gof))
set.seed(1)
t_boot <- seconds(bs <- bootstrap_p(w, no_of_sims = sets, threads = threads, xmax = Inf))
cat(sprintf("R words_bootstrap seconds=%.4f sets=%d threads=%d p=%.4f\n", t_boot, sets, threads, bs$p))
