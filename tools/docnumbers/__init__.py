"""The numbers README.md and docs/ quote, computed from the committed JSON (tools/doc_numbers.py)."""
