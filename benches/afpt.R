# Benchmark of the R package afpt (Klein Heerenbrink; "Tools for Modelling of Animal Flight Performance",
# CRAN afpt / GitHub MarcoKlH/afpt-r 1.1.0.3), for comparison with flapline's flightPerformance in Node.
# Times computeFlappingPower(bird, speed) (afpt defaults: ISA0 air, strokeplane 'opt') for afpt's example
# jackdaw, Bird(massTotal = 0.215, wingSpan = 0.67, wingArea = 0.0652, type = "passerine"), on 100 speeds
# (best of 3) and 1000 speeds (once), evenly spaced over 4-25 m/s, each as one vector call.
# afpt's code is NOT part of this repository: pass a folder holding afpt's R/*.R files.
#   Usage: Rscript benches/afpt.R <afpt-source-folder>
# Needs only base R (+ stats). The constants ISA0 and FLAPPINGMODELCOEFFS come from afpt's R/sysdata.rda
# if the folder has it, else from data_raw/sysdata.R (evaluated without its devtools::use_data() line;
# its FLIGHTCONDITION object is what CRAN calls ISA0).
main <- function(dir) {
  for (f in list.files(dir, pattern = "\\.[Rr]$", full.names = TRUE)) {
    exprs <- parse(f)
    for (e in exprs) if (!grepl("devtools::", paste(deparse(e), collapse = ""), fixed = TRUE)) eval(e, globalenv())
  }
  rda <- file.path(dir, "sysdata.rda")
  if (file.exists(rda)) load(rda, envir = globalenv())
  if (!exists("ISA0") && exists("FLIGHTCONDITION")) assign("ISA0", FLIGHTCONDITION, envir = globalenv())
  if (!exists("ISA0") || !exists("FLAPPINGMODELCOEFFS")) stop("ISA0/FLAPPINGMODELCOEFFS not found (need sysdata.rda or sysdata.R)")
  bird <- Bird(massTotal = 0.215, wingSpan = 0.67, wingArea = 0.0652, type = "passerine")
  t100 <- min(sapply(1:3, function(i) system.time(computeFlappingPower(bird, seq(4, 25, length.out = 100)))[["elapsed"]]))
  t1000 <- system.time(computeFlappingPower(bird, seq(4, 25, length.out = 1000)))[["elapsed"]]
  cat(sprintf("afpt    computeFlappingPower, 100 speeds (jackdaw)   %.3f s\n", t100))
  cat(sprintf("afpt    computeFlappingPower, 1000 speeds (jackdaw)  %.3f s\n", t1000))
}
args <- commandArgs(trailingOnly = TRUE)
if (length(args) < 1 || !dir.exists(args[1])) {
  cat("afpt    skipped: usage Rscript benches/afpt.R <afpt-source-folder> (afpt's R files are not in this repo)\n")
} else {
  tryCatch(main(args[1]), error = function(e) cat("afpt    skipped: ", conditionMessage(e), "\n", sep = ""))
}
quit(status = 0)
