<?xml version="1.0" encoding="UTF-8"?>
<ISO11783_TaskData VersionMajor="4" VersionMinor="3" ManagementSoftwareManufacturer="AgroOffice"
                   ManagementSoftwareVersion="12.4.1" DataTransferOrigin="1">
  <PFD A="PFD1" C="Pond in the middle" D="20000">
    <PLN A="1">
      <LSG A="1">
        <PNT A="2" C="42.150" D="24.750"/>
        <PNT A="2" C="42.150" D="24.752"/>
        <PNT A="2" C="42.151" D="24.752"/>
        <PNT A="2" C="42.151" D="24.750"/>
      </LSG>
      <LSG A="2">
        <PNT A="2" C="42.1504" D="24.7508"/>
        <PNT A="2" C="42.1504" D="24.7512"/>
        <PNT A="2" C="42.1506" D="24.7510"/>
      </LSG>
    </PLN>
  </PFD>
</ISO11783_TaskData>
