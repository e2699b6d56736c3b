# Speed is measured by `sare bench emg|import|control`; this folder holds
# scripts that run those commands and cross-check against other tools.
