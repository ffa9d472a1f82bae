#!/usr/bin/env bash
# Re-renders every golden image on purpose (GL and GLES). Review `git diff tests/goldens`
# (the file tool shows PNGs) before committing: a golden is a claim that the picture is right.
exec "$(dirname "$0")/../teardrop" bless
