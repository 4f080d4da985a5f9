"""`python -m mmframework` is `mmf`."""

from mmframework.cli import main

raise SystemExit(main())
