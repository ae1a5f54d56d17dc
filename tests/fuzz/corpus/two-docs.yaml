kind: modes
---
kind: maneuver
