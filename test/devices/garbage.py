# A device that answers every request with a line that is no JSON.
import sys
for line in sys.stdin:
    sys.stdout.write("this is not JSON\n")
    sys.stdout.flush()
