# devices: turntable and acquisition-board interfaces, wire codecs, serial and simulated drivers
# (QtCore + QtSerialPort, no widgets). Built by the devices issue; nothing here yet.
