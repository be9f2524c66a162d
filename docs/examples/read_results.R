# Loads one experiment's per-point and per-trial tables from a bikeofc result database.
#   Rscript docs/examples/read_results.R bikeofc.db [EXPERIMENT_ID]
# Needs the DBI, RSQLite and jsonlite packages (Debian: r-cran-dbi, r-cran-rsqlite,
# r-cran-jsonlite). Columns: docs/DATABASE.md.
library(DBI)
args <- commandArgs(trailingOnly = TRUE)
path <- if (length(args) >= 1) args[1] else "bikeofc.db"
db <- dbConnect(RSQLite::SQLite(), path, flags = RSQLite::SQLITE_RO)
id <- if (length(args) >= 2) as.integer(args[2]) else
  dbGetQuery(db, "SELECT MAX(id) AS id FROM experiments WHERE kind = 'trials'")$id
# The swept values (values_json) as columns beside each row.
with_values <- function(frame) {
  values <- do.call(rbind, lapply(frame$values_json, function(v) as.data.frame(jsonlite::fromJSON(v))))
  cbind(frame[setdiff(names(frame), "values_json")], values)
}
points <- with_values(dbGetQuery(db,
  "SELECT * FROM point_summary WHERE experiment_id = ? ORDER BY point", params = list(id)))
trials <- with_values(dbGetQuery(db,
  "SELECT t.*, p.values_json FROM trials t JOIN points p
     ON p.experiment_id = t.experiment_id AND p.point = t.point
   WHERE t.experiment_id = ? ORDER BY t.point, t.trial", params = list(id)))
trials$skid <- trials$skid == 1
print(points[c("point", "skid_pct", "skid_ci_low", "skid_ci_high", "rms_cog_lean_mean")])
print(aggregate(rms_cog_lean ~ point, data = trials[!trials$skid, ], FUN = mean))
dbDisconnect(db)
