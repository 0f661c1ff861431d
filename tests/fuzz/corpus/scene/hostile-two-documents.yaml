arm: {type: scara}
---
arm: {type: planar}
...
