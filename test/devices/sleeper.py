# A device that reads a request and never answers (it sleeps past any timeout).
import sys
import time
sys.stdin.readline()
time.sleep(30)
