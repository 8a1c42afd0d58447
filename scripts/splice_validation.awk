# Splices the tables of a validation.md (csph validate) into a Markdown file between markers:
#   <!-- validation:presets -->             the presets, ranked (the default first)
#   <!-- validation:cases -->               each case's worst error
#   <!-- validation:checks -->              every check
#   <!-- validation:checks rods,hertz -->   the checks of the cases named
#   <!-- validation:end -->                 ends any of them
# Usage: awk -f scripts/splice_validation.awk validation.md FILE.md > FILE.md.new
# Called by scripts/validate.sh; nothing between the markers is kept, so nothing there is typed.
FNR == NR {
  if ($0 ~ /^## /) section = $0
  if ($0 !~ /^\|/) { intable = 0; next }
  if (section == "" && $0 ~ /^\| preset /) intable = 1
  if (section == "") { if (intable) presets = presets $0 "\n"; next }
  if (section ~ /^## Each case/) { cases = cases $0 "\n"; next }
  if (section ~ /^## Every check/) {
    if (nhead < 2) { head = head $0 "\n"; ++nhead; next }
    split($0, f, "|"); c = f[2]; gsub(/^ +| +$/, "", c)
    rows[c] = rows[c] $0 "\n"; all = all $0 "\n"
  }
  next
}
/<!-- validation:(presets|cases|checks)[^>]*-->/ {
  print
  m = $0; sub(/.*<!-- validation:/, "", m); sub(/ *-->.*/, "", m)
  n = split(m, w, " ")
  if (w[1] == "presets") printf "%s", presets
  else if (w[1] == "cases") printf "%s", cases
  else if (n == 1) printf "%s%s", head, all
  else {
    printf "%s", head
    k = split(w[2], names, ",")
    for (i = 1; i <= k; ++i) {
      if (!(names[i] in rows)) { print "splice_validation.awk: no case " names[i] > "/dev/stderr"; bad = 1 }
      printf "%s", rows[names[i]]
    }
  }
  skip = 1
  next
}
/<!-- validation:end -->/ { skip = 0 }
!skip { print }
END { if (skip) { print "splice_validation.awk: a validation marker without <!-- validation:end -->" > "/dev/stderr"; exit 1 } if (bad) exit 1 }
