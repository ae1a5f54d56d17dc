,
-k$d: maneuvez`