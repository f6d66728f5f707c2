# A device that answers two observations ("small"), then dies.
import sys
for _ in range(2):
    sys.stdin.readline()
    sys.stdout.write('{"quality": "small"}\n')
    sys.stdout.flush()
sys.exit(3)
