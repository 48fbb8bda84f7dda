#!/usr/bin/env bash
# Writes phi3_kK.ltl for K = 2..12: F(snack@cus1) & ... & F(snack@cusK)
# (thesis Sec. 5.2, "serve snacks to all customers").
set -euo pipefail
cd "$(dirname "$0")"
for k in $(seq 2 12); do
  f=""
  for i in $(seq 1 "$k"); do f+="${f:+ & }F(snack@cus$i)"; done
  printf '# phi3 (thesis Sec. 5.2), k = %d customers: serve snacks to all customers.\n%s\n' "$k" "$f" > "phi3_k$k.ltl"
done
