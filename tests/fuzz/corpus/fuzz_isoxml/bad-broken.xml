<?xml version="1.0" encoding="UTF-8"?>
<ISO11783_TaskData VersionMajor="4" VersionMinor="3" ManagementSoftwareManufacturer="AgroOffice"
                   ManagementSoftwareVersion="12.4.1" DataTransferOrigin="1">
  <PFD A="PFD1" C="Cut short" D="10000">
    <PLN A="1">
      <LSG A="1">
        <PNT A="2" C="42.150" D="24.750"/>
      </PLN>
    </LSG>
  </PFD>
</ISO11783_TaskData>
