# programs are added by the core issue
